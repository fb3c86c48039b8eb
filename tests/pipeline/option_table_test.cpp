// c3to/option_table.hpp: one binding per option gives the schema, the copy from Params and the
// range check of a struct.

#include "c3to/option_table.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace c3to {
namespace {

enum class Mode { kFast, kExact };

struct Inner {
  int count = 7;
};

struct Options {
  double size = 0.25;
  std::int64_t steps = 4;
  bool on = true;
  Mode mode = Mode::kExact;
  std::string file;
  Vec3 corner = Vec3(1, 2, 3);
  double limit = std::numeric_limits<double>::infinity();
  Inner inner;
};

const OptionTable<Options>& table() {
  static const OptionTable<Options> t = [] {
    OptionTable<Options> t;
    t.add("size", &Options::size, "m", "edge").range(0.1, 2.0);
    t.add("steps", &Options::steps, "", "how many").min(1);
    t.add("on", &Options::on, "", "switch");
    t.choice("mode", &Options::mode, {{"fast", Mode::kFast}, {"exact", Mode::kExact}}, "how");
    t.path("file", &Options::file, "input");
    t.add("corner", &Options::corner, "m", "a point");
    t.add_none("limit", &Options::limit, "s", "0: none", 0.0, std::numeric_limits<double>::infinity()).min(0.0);
    t.add("count", nested(&Options::inner, &Inner::count), "", "nested").range(0, 10);
    return t;
  }();
  return t;
}

TEST(OptionTable, TheSchemaTakesItsDefaultsFromTheStruct) {
  ParamSchema schema;
  table().declare(schema);
  ASSERT_EQ(schema.specs().size(), 8u);
  const ParamSpec& size = *schema.find("size");
  EXPECT_EQ(size.type, ParamType::kDouble);
  EXPECT_EQ(std::get<double>(size.default_value), 0.25);
  EXPECT_EQ(size.unit, "m");
  EXPECT_EQ(size.expectation(), "a finite double in [0.1, 2]");
  EXPECT_EQ(std::get<std::int64_t>(schema.find("steps")->default_value), 4);
  EXPECT_EQ(std::get<std::string>(schema.find("mode")->default_value), "exact");
  EXPECT_EQ(schema.find("mode")->choices, (std::vector<std::string>{"fast", "exact"}));
  EXPECT_TRUE(schema.find("file")->is_path);
  EXPECT_EQ(std::get<std::vector<double>>(schema.find("corner")->default_value), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(std::get<double>(schema.find("limit")->default_value), 0.0);  // infinity is written 0
  EXPECT_EQ(std::get<std::int64_t>(schema.find("count")->default_value), 7);
}

TEST(OptionTable, ReadCopiesEveryParameterIntoTheStruct) {
  ParamSchema schema;
  table().declare(schema);
  Params p = Params::defaults(schema, "test.yaml: thing");
  p.set("size", 1.5);
  p.set("steps", std::int64_t{9});
  p.set("on", false);
  p.set("mode", std::string("fast"));
  p.set("file", std::string("a.bin"));
  p.set("corner", std::vector<double>{-1, 0, 1});
  p.set("limit", 2.5);
  p.set("count", std::int64_t{3});
  const Options o = table().read(p);
  EXPECT_EQ(o.size, 1.5);
  EXPECT_EQ(o.steps, 9);
  EXPECT_FALSE(o.on);
  EXPECT_EQ(o.mode, Mode::kFast);
  EXPECT_EQ(o.file, "a.bin");
  EXPECT_EQ(o.corner, Vec3(-1, 0, 1));
  EXPECT_EQ(o.limit, 2.5);
  EXPECT_EQ(o.inner.count, 3);
  p.set("limit", 0.0);
  EXPECT_EQ(table().read(p).limit, std::numeric_limits<double>::infinity());
  p.set("size", std::int64_t{1});  // an int stands for a double, as Params::real() reads it
  EXPECT_EQ(table().read(p).size, 1.0);
}

TEST(OptionTable, CheckRefusesWhatTheSchemaRefusesNamingOriginAndOption) {
  ParamSchema schema;
  table().declare(schema);
  Params p = Params::defaults(schema, "test.yaml: thing");
  p.set("size", 3.0);  // set directly, past the schema: read() copies, check() refuses
  const Options read = table().read(p);
  EXPECT_EQ(read.size, 3.0);
  try {
    table().check(read, "test.yaml: thing");
    FAIL() << "size 3 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "test.yaml: thing: 'size' must be a finite double in [0.1, 2], got 3");
  }
  p.set("size", std::string("big"));  // the wrong type is an error of read() itself
  try {
    table().read(p);
    FAIL() << "a string size accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "test.yaml: thing: 'size' must be a finite double in [0.1, 2], got \"big\"");
  }
  p = Params::defaults(schema, "test.yaml: thing");
  p.set("mode", std::string("slow"));  // no such choice
  try {
    table().read(p);
    FAIL() << "mode slow accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "test.yaml: thing: 'mode' must be one of: fast, exact, got \"slow\"");
  }
  Options o;
  EXPECT_NO_THROW(table().check(o, "code"));
  o.size = 0.1;  // the edges are inside
  EXPECT_NO_THROW(table().check(o, "code"));
  o.size = 0.099;
  EXPECT_THROW(table().check(o, "code"), Error);
  o = Options{};
  o.inner.count = 11;
  try {
    table().check(o, "code");
    FAIL() << "count 11 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "code: 'count' must be an int in [0, 10], got 11");
  }
  o = Options{};
  o.mode = static_cast<Mode>(5);
  EXPECT_THROW(table().check(o, "code"), Error);
}

TEST(OptionTable, AnOptionBoundTwiceIsAnError) {
  OptionTable<Options> t;
  t.add("size", &Options::size, "m", "edge");
  EXPECT_THROW(t.add("size", &Options::size, "m", "again"), Error);
}

}  // namespace
}  // namespace c3to
