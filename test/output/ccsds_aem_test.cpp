// The AEM text (engine/output/ccsds_aem.cpp): quaternion components in the order Q1 Q2 Q3 QC,
// the scalar made non-negative (q and -q are the same attitude), DATA_START/DATA_STOP framing.

#include <doctest/doctest.h>

#include <cmath>

#include "output/ccsds.hpp"

using namespace mast;

TEST_CASE("AEM: Q1 Q2 Q3 QC of quat_body_to_eci, QC >= 0") {
  CcsdsTrack t;
  t.name = "upper_stage";
  t.t_s = {0.0, 1.0};
  t.pos_eci_m.assign(2, Vec3::Zero());
  t.vel_eci_mps.assign(2, Vec3::Zero());
  // 90 deg about z, then the same attitude with the opposite sign
  const double c = std::sqrt(0.5);
  t.quat_body_to_eci = {Quat(c, 0, 0, c), Quat(-c, 0, 0, -c)};
  CcsdsHeader h;
  h.creation_date_utc = "2026-01-01T00:00:00";
  const std::string s = ccsds_aem(h, {t});
  CHECK(s.rfind("CCSDS_AEM_VERS = 2.0\n", 0) == 0);
  CHECK(s.find("REF_FRAME_A = EME2000\nREF_FRAME_B = SC_BODY_1\n") != std::string::npos);
  CHECK(s.find("ATTITUDE_TYPE = QUATERNION\nMETA_STOP\n\nDATA_START\n") != std::string::npos);
  CHECK(s.find("2000-01-01T11:58:50.816000 0.000000000000 0.000000000000 0.707106781187 "
               "0.707106781187\n") != std::string::npos);
  CHECK(s.find("2000-01-01T11:58:51.816000 0.000000000000 0.000000000000 0.707106781187 "
               "0.707106781187\nDATA_STOP\n") != std::string::npos);
}
