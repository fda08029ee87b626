// mast report on the command line: usage and input errors (the page itself: report_test.cpp,
// and make test-browser).

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "test_support.hpp"

namespace {

std::string q(const std::filesystem::path& p) { return mast::test::sh_quote(p.string()); }

mast::test::CliResult mast_report(const std::string& args, const std::filesystem::path& dir) {
  return mast::test::run_mast("report " + args, dir);
}

}  // namespace

TEST_CASE("mast report: help, usage errors and bad directories") {
  const auto dir = mast::test::fresh_dir("report_cli");
  const auto empty = mast::test::fresh_dir("report_cli/empty");
  mast::test::CliResult r = mast_report("--help", dir);
  CHECK(r.status == 0);
  CHECK(r.out.find("usage: mast report DIR") != std::string::npos);
  r = mast_report("", dir);
  CHECK(r.status == 64);
  r = mast_report(q(empty) + " --max-mb lots", dir);
  CHECK(r.status == 64);
  CHECK(r.err.find("--max-mb needs a positive number") != std::string::npos);
  r = mast_report(q(dir / "nope"), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("is not a directory") != std::string::npos);
  r = mast_report(q(empty), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("neither a run directory") != std::string::npos);
  r = mast_report(q(empty) + " --scenario /nonexistent.json", dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("/nonexistent.json") != std::string::npos);
}
