#pragma once
// The envelope of a field source's exported changes (FieldSource::export_changes and
// apply_changes, c3to/distance_field.hpp), shared by every field class that exports them, and the
// checked little-endian reader and writer its payload is made with. Header-only: a plugin uses it
// without linking more than the API.
//
// Layout (little-endian, as every c3to binary file):
//
//   char[8]  magic "C3TOCHNG"
//   uint32   envelope version (kChangeEnvelopeVersion)
//   uint32   length of the class name L, then L bytes: the exporting class ("voxel_esdf_field")
//   uint32   the class's own payload format version
//   uint64   base revision: what the receiver must hold (0: a full export, applies to any)
//   uint64   revision the receiver holds after applying them
//   uint64   payload length P
//   uint64   FNV-1a 64 of the payload (a corrupted payload is refused, not applied)
//   P bytes  payload, the class's own format
//
// Every read checks the length first, so truncated or corrupted bytes are a c3to::Error that says
// what was wrong, never a read past the end.

#include "c3to/error.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace c3to {

inline constexpr std::uint32_t kChangeEnvelopeVersion = 1;
inline constexpr char kChangeMagic[8] = {'C', '3', 'T', 'O', 'C', 'H', 'N', 'G'};

/// FNV-1a, 64 bits: the payload's checksum (detects corruption, not tampering).
inline std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= data[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// Appends plain values to a byte vector, little-endian (the host's order on every target c3to
/// builds for: x86-64 and aarch64).
class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "put() writes plain values");
    put_bytes(&value, sizeof(T));
  }
  void put_bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
  }
  void reserve(std::size_t size) { bytes_.reserve(size); }
  std::size_t size() const { return bytes_.size(); }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Reads plain values from a byte range; every read past the end throws c3to::Error naming
/// `what` (e.g. "voxel_esdf_field changes"), the offset and what was being read.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size, std::string what)
      : data_(data), size_(size), what_(std::move(what)) {}

  template <class T>
  T get(const char* item) {
    static_assert(std::is_trivially_copyable_v<T>, "get() reads plain values");
    T value;
    std::memcpy(&value, take(sizeof(T), item), sizeof(T));
    return value;
  }
  /// The next `size` bytes (valid as long as the range given to the constructor).
  const std::uint8_t* take(std::size_t size, const char* item) {
    if (size > size_ - offset_) {
      throw Error(what_ + ": truncated: " + item + " needs " + std::to_string(size) + " bytes at offset " +
                  std::to_string(offset_) + ", " + std::to_string(size_ - offset_) + " are left");
    }
    const std::uint8_t* p = data_ + offset_;
    offset_ += size;
    return p;
  }
  std::size_t remaining() const { return size_ - offset_; }
  /// Throws unless every byte was read.
  void expect_end() const {
    if (offset_ != size_) {
      throw Error(what_ + ": " + std::to_string(size_ - offset_) + " unexpected bytes after the end at offset " +
                  std::to_string(offset_));
    }
  }
  const std::string& what() const { return what_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
  std::string what_;
};

/// The envelope's fields (see the layout above).
struct ChangeHeader {
  std::string field_class;          ///< the exporting class, e.g. "octomap_field"
  std::uint32_t format_version = 0; ///< the class's payload format
  std::uint64_t base = 0;           ///< the revision the receiver must hold; 0: a full export
  std::uint64_t revision = 0;       ///< the revision after applying
};

/// The envelope around `payload`: header, checksum, payload.
inline std::vector<std::uint8_t> wrap_changes(const ChangeHeader& header, const std::vector<std::uint8_t>& payload) {
  ByteWriter w;
  w.reserve(64 + header.field_class.size() + payload.size());
  w.put_bytes(kChangeMagic, sizeof(kChangeMagic));
  w.put(kChangeEnvelopeVersion);
  w.put(static_cast<std::uint32_t>(header.field_class.size()));
  w.put_bytes(header.field_class.data(), header.field_class.size());
  w.put(header.format_version);
  w.put(header.base);
  w.put(header.revision);
  w.put(static_cast<std::uint64_t>(payload.size()));
  w.put(fnv1a64(payload.data(), payload.size()));
  w.put_bytes(payload.data(), payload.size());
  return std::move(w.bytes());
}

/// An unwrapped envelope: its header and a reader over its payload.
struct UnwrappedChanges {
  ChangeHeader header;
  ByteReader payload;
};

namespace detail {

/// Reads the envelope's header up to its payload (magic, envelope version, class, format,
/// revisions); leaves `r` at the payload length.
inline ChangeHeader read_header(ByteReader& r) {
  const std::string& what = r.what();
  if (std::memcmp(r.take(sizeof(kChangeMagic), "the magic bytes"), kChangeMagic, sizeof(kChangeMagic)) != 0) {
    throw Error(what + ": not c3to field changes (expected the magic bytes 'C3TOCHNG')");
  }
  const auto envelope = r.get<std::uint32_t>("the envelope version");
  if (envelope != kChangeEnvelopeVersion) {
    throw Error(what + ": envelope version " + std::to_string(envelope) + ", this build reads version " +
                std::to_string(kChangeEnvelopeVersion));
  }
  ChangeHeader h;
  const auto name_size = r.get<std::uint32_t>("the class name's length");
  if (name_size > 256) throw Error(what + ": corrupt header: a class name of " + std::to_string(name_size) + " bytes");
  const std::uint8_t* name = r.take(name_size, "the class name");
  h.field_class.assign(reinterpret_cast<const char*>(name), name_size);
  h.format_version = r.get<std::uint32_t>("the format version");
  h.base = r.get<std::uint64_t>("the base revision");
  h.revision = r.get<std::uint64_t>("the revision");
  if (h.revision <= h.base) {
    throw Error(what + ": corrupt header: revision " + std::to_string(h.revision) + " is not after the base revision " +
                std::to_string(h.base));
  }
  return h;
}

}  // namespace detail

/// The header of the changes in `data` alone, for a transport that routes them without applying
/// them (which revision they bring a receiver to, from which). Throws c3to::Error for bytes that
/// are no changes, another envelope version or a truncated header; the payload is not checked.
inline ChangeHeader read_change_header(const std::uint8_t* data, std::size_t size) {
  if (!data && size > 0) throw Error("field changes: null data of " + std::to_string(size) + " bytes");
  ByteReader r(data, size, "field changes");
  return detail::read_header(r);
}

/// Checks the envelope of `data` for `field_class` at `format_version` (magic, envelope
/// version, class, format, lengths, checksum) and returns its header and a reader over the
/// payload. Throws c3to::Error naming what is wrong: not changes at all, truncated, another
/// class or format version, a corrupted payload. The base revision is the caller's to check.
inline UnwrappedChanges unwrap_changes(const std::uint8_t* data, std::size_t size, const std::string& field_class,
                                       std::uint32_t format_version) {
  const std::string what = field_class + " changes";
  if (!data && size > 0) throw Error(what + ": null data of " + std::to_string(size) + " bytes");
  ByteReader r(data, size, what);
  ChangeHeader h = detail::read_header(r);
  if (h.field_class != field_class) {
    throw Error(what + ": the changes come from class '" + h.field_class + "', this source is a '" + field_class + "'");
  }
  if (h.format_version != format_version) {
    throw Error(what + ": format version " + std::to_string(h.format_version) + ", this build reads version " +
                std::to_string(format_version));
  }
  const auto payload_size = r.get<std::uint64_t>("the payload length");
  const auto checksum = r.get<std::uint64_t>("the checksum");
  if (payload_size != r.remaining()) {
    throw Error(what + ": " + (payload_size > r.remaining() ? "truncated" : "trailing bytes") + ": the header announces " +
                std::to_string(payload_size) + " payload bytes, " + std::to_string(r.remaining()) + " follow");
  }
  const std::uint8_t* payload = r.take(static_cast<std::size_t>(payload_size), "the payload");
  if (fnv1a64(payload, static_cast<std::size_t>(payload_size)) != checksum) {
    throw Error(what + ": corrupted: the payload's checksum does not match its header");
  }
  return UnwrappedChanges{h, ByteReader(payload, static_cast<std::size_t>(payload_size), what)};
}

/// The base revision check every receiver makes: a full export (base 0) applies to any source,
/// changes only to one that holds their base revision.
inline void check_change_base(const ChangeHeader& h, std::uint64_t held) {
  if (h.base != 0 && h.base != held) {
    throw Error(h.field_class + " changes: they apply to revision " + std::to_string(h.base) + ", this source holds " +
                (held == 0 ? std::string("none (it needs a full export first)") : "revision " + std::to_string(held)));
  }
}

}  // namespace c3to
