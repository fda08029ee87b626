// The Orbit Ephemeris Message of a run (CCSDS 502.0-B-3, KVN): one segment per body.

#include <cstdio>

#include "output/ccsds.hpp"

namespace mast {

std::vector<std::size_t> ccsds_distinct_samples(const std::vector<double>& t) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (k + 1 == t.size() || t[k + 1] != t[k]) out.push_back(k);
  return out;
}

std::string ccsds_creation_lines(const CcsdsHeader& h) {
  return "CREATION_DATE = " + (h.creation_date_utc.empty() ? ccsds_now_utc() : h.creation_date_utc) +
         "\nORIGINATOR = " + h.originator + "\n";
}

std::string ccsds_segment_meta(const CcsdsHeader& h, const CcsdsTrack& b,
                               const std::vector<std::size_t>& keep, const char* frame_lines) {
  return "\nMETA_START\nOBJECT_NAME = " + b.name + "\nOBJECT_ID = " + b.name +
         "\nCENTER_NAME = EARTH\n" + frame_lines + "TIME_SYSTEM = UTC\nSTART_TIME = " +
         ccsds_time_string(ccsds_utc_us(h.epoch_julian_date_tt, b.t_s[keep.front()])) +
         "\nSTOP_TIME = " +
         ccsds_time_string(ccsds_utc_us(h.epoch_julian_date_tt, b.t_s[keep.back()])) + "\n";
}

std::string ccsds_oem(const CcsdsHeader& h, const std::vector<CcsdsTrack>& bodies) {
  std::string s = "CCSDS_OEM_VERS = 3.0\n";
  if (!h.comment.empty()) s += "COMMENT " + h.comment + "\n";
  s += "COMMENT MAST's ECI frame (inertial, z along the Earth's axis, no precession or nutation)\n";
  s += "COMMENT is written as EME2000; each body's centre of mass, km and km/s\n";
  s += ccsds_creation_lines(h);
  char line[256];
  for (const CcsdsTrack& b : bodies) {
    const std::vector<std::size_t> keep = ccsds_distinct_samples(b.t_s);
    if (keep.empty()) continue;
    s += ccsds_segment_meta(h, b, keep, "REF_FRAME = EME2000\n");
    s += "META_STOP\n\n";
    for (std::size_t k : keep) {
      const Vec3 p = b.pos_eci_m[k] * 1e-3, v = b.vel_eci_mps[k] * 1e-3;
      std::snprintf(line, sizeof line, " %.9f %.9f %.9f %.12f %.12f %.12f\n", p.x(), p.y(), p.z(),
                    v.x(), v.y(), v.z());
      s += ccsds_time_string(ccsds_utc_us(h.epoch_julian_date_tt, b.t_s[k]));
      s += line;
    }
  }
  return s;
}

}  // namespace mast
