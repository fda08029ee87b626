// The OEM text (engine/output/ccsds_oem.cpp): header keywords first, one segment per body,
// km and km/s, a repeated end time written once (the last sample). The full read-back with an
// independent parser is test/output/ccsds_read_back.py.

#include <doctest/doctest.h>

#include <sstream>

#include "output/ccsds.hpp"

using namespace mast;

namespace {

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

CcsdsTrack track(const std::string& name) {
  CcsdsTrack t;
  t.name = name;
  t.t_s = {0.0, 10.0, 10.0};
  t.pos_eci_m = {Vec3(7178137.0, 0, 0), Vec3(7178000.5, 74000.25, 0), Vec3(7178000.0, 74000.0, 0)};
  t.vel_eci_mps = {Vec3(0, 7450.5, 0), Vec3(-76.0, 7450.0, 0), Vec3(-77.0, 7450.0, 1.0)};
  t.quat_body_to_eci.assign(3, Quat::Identity());
  return t;
}

}  // namespace

TEST_CASE("OEM: header, one segment per body, last sample of a repeated time") {
  CcsdsHeader h;
  h.creation_date_utc = "2026-01-01T00:00:00";
  const auto l = lines(ccsds_oem(h, {track("upper_stage"), track("mini_sat")}));
  REQUIRE(l.size() > 10);
  CHECK(l[0] == "CCSDS_OEM_VERS = 3.0");
  int segments = 0, data = 0;
  for (const auto& x : l) {
    segments += x == "META_START";
    data += x.rfind("2000-01-01T", 0) == 0;
  }
  CHECK(segments == 2);
  CHECK(data == 4);  // two distinct times per body
  const std::string text = ccsds_oem(h, {track("b")});
  CHECK(text.find("OBJECT_NAME = b\nOBJECT_ID = b\nCENTER_NAME = EARTH\nREF_FRAME = EME2000\n"
                  "TIME_SYSTEM = UTC\nSTART_TIME = 2000-01-01T11:58:50.816000\n"
                  "STOP_TIME = 2000-01-01T11:59:00.816000\nMETA_STOP") != std::string::npos);
  // the repeated time keeps the last sample, in km and km/s
  CHECK(text.find("2000-01-01T11:59:00.816000 7178.000000000 74.000000000 0.000000000 "
                  "-0.077000000000 7.450000000000 0.001000000000") != std::string::npos);
  CHECK(text.find("7178.000500000") == std::string::npos);
}
