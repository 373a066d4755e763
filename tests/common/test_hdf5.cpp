// h5::File: round trips of every kind of value we store, and errors that name the path.
#include <suspension/common/error.hpp>
#include <suspension/common/hdf5.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <limits>

namespace fs = std::filesystem;
using suspension::h5::File;

namespace {
fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("suspension-test-h5-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}
}  // namespace

TEST(Hdf5, RoundTripsDatasetsAttributesAndStrings) {
  const auto path = scratch("round.h5");
  {
    auto f = File::create(path);
    f.write("/series/time", std::vector<double>{0.0, 0.5, 1.0e-300, -2.5}, "t*");
    f.write("/series/step", std::vector<std::int64_t>{1, 2, std::numeric_limits<std::int64_t>::max()});
    f.write_scalar("/result/viscosity", 0.123456789012345678, "m/(a t*)");
    f.write_matrix("/m", {1, 2, 3, 4, 5, 6}, 2, 3);
    f.write_string("/scene", "method: pd\nconcentration: 0.3\n");
    f.set_attribute("/parameters", "a", 0.3);
    f.set_attribute("/parameters", "n", std::int64_t{40000});
    f.set_attribute("/parameters", "placement", "random");
    f.set_attribute("/parameters", "box", std::vector<double>{1.0, 2.0});
    suspension::h5::write_provenance(f, "test");
    f.close();
  }
  auto f = File::open_read(path);
  EXPECT_EQ(f.read_doubles("/series/time"), (std::vector<double>{0.0, 0.5, 1.0e-300, -2.5}));
  EXPECT_EQ(f.read_ints("/series/step").back(), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(f.read_scalar("/result/viscosity"), 0.123456789012345678);  // bit-exact
  EXPECT_EQ(f.attribute_string("/result/viscosity", "units"), "m/(a t*)");
  EXPECT_EQ(f.read_doubles("/m").size(), 6u);
  EXPECT_EQ(f.read_string("/scene"), "method: pd\nconcentration: 0.3\n");
  EXPECT_EQ(f.attribute_double("/parameters", "a"), 0.3);
  EXPECT_EQ(f.attribute_int("/parameters", "n"), 40000);
  EXPECT_EQ(f.attribute_string("/parameters", "placement"), "random");
  EXPECT_TRUE(f.has_attribute("/", "commit"));
  EXPECT_FALSE(f.has_attribute("/", "nonexistent"));
  EXPECT_TRUE(f.exists("/series/time"));
  EXPECT_FALSE(f.exists("/series/nothing"));
  EXPECT_FALSE(f.exists("/nothing/deeper"));
  const auto names = f.list("/series");
  EXPECT_EQ(names, (std::vector<std::string>{"step", "time"}));
}

TEST(Hdf5, OverwritingADatasetReplacesIt) {
  const auto path = scratch("over.h5");
  auto f = File::create(path);
  f.write("/x", std::vector<double>{1, 2, 3});
  f.write("/x", std::vector<double>{4});
  EXPECT_EQ(f.read_doubles("/x"), std::vector<double>{4});
  f.write("/empty", std::vector<double>{});
  EXPECT_TRUE(f.read_doubles("/empty").empty());
}

TEST(Hdf5, ErrorsNameTheFileAndObject) {
  const auto path = scratch("err.h5");
  { auto f = File::create(path); f.write("/a", std::vector<double>{1}); }
  auto f = File::open_read(path);
  try {
    (void)f.read_doubles("/missing");
    FAIL() << "no exception";
  } catch (const suspension::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/missing"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("err.h5"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)f.read_scalar("/a/b"), suspension::Error);
  EXPECT_THROW(File::open_read(scratch("does-not-exist.h5")), suspension::Error);
  const auto text = scratch("not-hdf5.h5");
  { std::FILE* out = std::fopen(text.c_str(), "w"); std::fputs("hello", out); std::fclose(out); }
  EXPECT_THROW(File::open_read(text), suspension::Error);
}
