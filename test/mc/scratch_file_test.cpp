// The scratch file of doubles (mc/scratch_file.hpp): values read back as written at their
// offsets, overwritten in place, nothing left in the directory, the temporary directory when
// the given one cannot hold the file, and reads past the end are errors.

#include "mc/scratch_file.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

TEST_CASE("scratch file: values at their offsets, overwritten in place, unlinked at once") {
  const fs::path dir = test::fresh_dir("mc/scratch_file");
  ScratchFile f(dir.string());
  CHECK(f.dir() == dir.string());
  // nothing in the directory: the file was unlinked when it was made
  CHECK(fs::directory_iterator(dir) == fs::directory_iterator());
  std::vector<double> a(1000), b(7);
  for (size_t i = 0; i < a.size(); ++i) a[i] = 0.1 * static_cast<double>(i) - 3.0;
  for (size_t i = 0; i < b.size(); ++i) b[i] = 1e300 / static_cast<double>(i + 1);
  f.write(0, a.data(), a.size());
  f.write(5000, b.data(), b.size());  // a hole between them
  std::vector<double> back(a.size());
  f.read(0, back.data(), back.size());
  CHECK(back == a);
  std::vector<double> tail(b.size());
  f.read(5000, tail.data(), tail.size());
  CHECK(tail == b);
  // overwrite a part of a: the rest stays
  const double x[3] = {-1.5, 2.5, -0.0};
  f.write(10, x, 3);
  f.read(9, back.data(), 5);
  CHECK(back[0] == a[9]);
  CHECK(back[1] == -1.5);
  CHECK(back[2] == 2.5);
  CHECK(back[3] == 0.0);
  CHECK(back[4] == a[13]);
  // the hole reads as zeros
  f.read(1000, back.data(), 4);
  CHECK(back[0] == 0.0);
  CHECK(back[3] == 0.0);
  // past the end: an error, not a short read
  CHECK_THROWS_WITH_AS(f.read(5005, tail.data(), 3), doctest::Contains("past its end"),
                       std::runtime_error);
  // two files are two files
  ScratchFile g(dir.string());
  g.write(0, x, 3);
  f.read(0, back.data(), 3);
  CHECK(back[0] == a[0]);
}

TEST_CASE("scratch file: a directory that cannot hold it gives the temporary directory") {
  const fs::path dir = test::fresh_dir("mc/scratch_file_missing");
  ScratchFile f((dir / "no" / "such").string());
  CHECK(f.dir() == fs::temp_directory_path().string());
  const double v[2] = {4.0, 5.0};
  f.write(0, v, 2);
  double w[2] = {0.0, 0.0};
  f.read(0, w, 2);
  CHECK(w[1] == 5.0);
  CHECK(!fs::exists(dir / "no"));
}
