// Reading input files safely (engine/scenario/input_file.cpp): only regular files, bounded.

#include <doctest/doctest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "scenario/input_file.hpp"
#include "test_support.hpp"

using mast::InputFileProblem;

TEST_CASE("input_file: regular files are read; anything else is refused at once") {
  const std::filesystem::path dir = mast::test::fresh_dir("scenario/input_file");
  mast::test::write_text(dir / "a.json", "{\"x\": 1}");
  const mast::InputFile ok = mast::read_input_file((dir / "a.json").string(), 100);
  CHECK(ok.ok());
  CHECK(ok.text == "{\"x\": 1}");
  // exactly at the limit, and one byte over it
  CHECK(mast::read_input_file((dir / "a.json").string(), 8).ok());
  const mast::InputFile big = mast::read_input_file((dir / "a.json").string(), 7);
  CHECK(big.problem == InputFileProblem::kTooLarge);
  CHECK(big.text.empty());

  CHECK(mast::read_input_file((dir / "none.json").string(), 100).problem == InputFileProblem::kMissing);
  CHECK(mast::read_input_file((dir / "a.json/x").string(), 100).problem == InputFileProblem::kMissing);
  CHECK(mast::read_input_file(dir.string(), 100).problem == InputFileProblem::kDirectory);

  // a FIFO nobody writes to: refused without waiting for a writer
  const std::string fifo = (dir / "fifo").string();
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const auto t0 = std::chrono::steady_clock::now();
  const mast::InputFile f = mast::read_input_file(fifo, 100);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
  CHECK(f.problem == InputFileProblem::kNotRegular);
  CHECK(f.detail == "a FIFO");
  const mast::InputFile dev = mast::read_input_file("/dev/zero", 100);
  CHECK(dev.problem == InputFileProblem::kNotRegular);
  CHECK(dev.detail == "a character device");
  // a symbolic link to a regular file is read as the file
  std::filesystem::create_symlink(dir / "a.json", dir / "link.json");
  CHECK(mast::read_input_file((dir / "link.json").string(), 100).text == ok.text);
}

TEST_CASE("input_file: an unreadable file gives the system's reason") {
  if (geteuid() == 0) return;  // root reads every file
  const std::filesystem::path dir = mast::test::fresh_dir("scenario/input_file_perm");
  mast::test::write_text(dir / "secret.json", "{}");
  std::filesystem::permissions(dir / "secret.json", std::filesystem::perms::none);
  const mast::InputFile f = mast::read_input_file((dir / "secret.json").string(), 100);
  CHECK(f.problem == InputFileProblem::kUnreadable);
  CHECK(f.detail == "Permission denied");
}
