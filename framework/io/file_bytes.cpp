// File access and bzip2 decompression shared by the readers.

#include "c3to/error.hpp"
#include "c3to/io.hpp"
#include "text_scan.hpp"

#include <bzlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace c3to::io {

std::string read_file_bytes(const std::string& path) {
  // An ifstream opens a directory and reads it as empty: every reader would then call it a
  // malformed or empty file.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw Error(path + ": is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  return buffer.str();
}

std::string format_extension(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  if (detail::ends_with_nocase(name, ".bz2")) name.resize(name.size() - 4);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? std::string() : name.substr(dot);
}

std::string decompress_bz2(std::string_view bytes, const std::string& origin, std::size_t max_bytes) {
  if (bytes.empty()) throw Error(origin + ": empty file, expected bzip2 data");
  std::string out;
  std::size_t consumed = 0;
  // A file may hold several concatenated streams (parallel bzip2 writes them).
  do {
    bz_stream stream;
    std::memset(&stream, 0, sizeof(stream));
    if (BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK) throw Error(origin + ": cannot start bzip2 decompression");
    stream.next_in = const_cast<char*>(bytes.data() + consumed);
    stream.avail_in = static_cast<unsigned>(std::min<std::size_t>(bytes.size() - consumed, 1u << 30));
    int status = BZ_OK;
    while (status == BZ_OK) {
      if (out.size() >= max_bytes) {
        BZ2_bzDecompressEnd(&stream);
        throw Error(origin + ": bzip2 data decompresses to more than " + std::to_string(max_bytes) + " bytes");
      }
      const std::size_t used = out.size();
      const std::size_t chunk = std::min<std::size_t>(std::max<std::size_t>(used, 1 << 16), max_bytes - used);
      out.resize(used + chunk);
      stream.next_out = out.data() + used;
      stream.avail_out = static_cast<unsigned>(std::min<std::size_t>(chunk, 1u << 30));
      const unsigned before_in = stream.avail_in;
      status = BZ2_bzDecompress(&stream);
      out.resize(used + (std::min<std::size_t>(chunk, 1u << 30) - stream.avail_out));
      if (status == BZ_OK && stream.avail_in == 0 && before_in == stream.avail_in && out.size() == used) {
        status = BZ_UNEXPECTED_EOF;
      }
    }
    consumed = bytes.size() - stream.avail_in;
    BZ2_bzDecompressEnd(&stream);
    if (status == BZ_DATA_ERROR_MAGIC) throw Error(origin + ": not bzip2 data (bad magic bytes)");
    if (status == BZ_DATA_ERROR) throw Error(origin + ": corrupt bzip2 data (checksum or block error)");
    if (status == BZ_UNEXPECTED_EOF) throw Error(origin + ": truncated bzip2 data (the stream ends early)");
    if (status != BZ_STREAM_END) throw Error(origin + ": bzip2 decompression failed (code " + std::to_string(status) + ")");
  } while (consumed < bytes.size());
  return out;
}

}  // namespace c3to::io
