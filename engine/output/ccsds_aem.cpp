// The Attitude Ephemeris Message of a run (CCSDS 504.0-B-2, KVN): one quaternion segment per
// body.

#include <cstdio>

#include "output/ccsds.hpp"

namespace mast {

std::string ccsds_aem(const CcsdsHeader& h, const std::vector<CcsdsTrack>& bodies) {
  std::string s = "CCSDS_AEM_VERS = 2.0\n";
  if (!h.comment.empty()) s += "COMMENT " + h.comment + "\n";
  s += "COMMENT Q1 Q2 Q3 QC rotate EME2000 (MAST ECI) into the body axes: body coordinates\n";
  s += "COMMENT of an EME2000 vector v are q* v q with q = QC + Q1 i + Q2 j + Q3 k\n";
  s += ccsds_creation_lines(h);
  char line[160];
  for (const CcsdsTrack& b : bodies) {
    // the last of equal times, as in the OEM
    const std::vector<std::size_t> keep = ccsds_distinct_samples(b.t_s);
    if (keep.empty()) continue;
    s += ccsds_segment_meta(h, b, keep, "REF_FRAME_A = EME2000\nREF_FRAME_B = SC_BODY_1\n");
    s += "ATTITUDE_TYPE = QUATERNION\n";
    s += "META_STOP\n\nDATA_START\n";
    for (std::size_t k : keep) {
      Quat q = b.quat_body_to_eci[k].normalized();
      if (q.w() < 0.0) q.coeffs() = -q.coeffs();
      // + 0.0: no "-0.000000000000" from a flipped zero
      std::snprintf(line, sizeof line, " %.12f %.12f %.12f %.12f\n", q.x() + 0.0, q.y() + 0.0,
                    q.z() + 0.0, q.w() + 0.0);
      s += ccsds_time_string(ccsds_utc_us(h.epoch_julian_date_tt, b.t_s[k]));
      s += line;
    }
    s += "DATA_STOP\n";
  }
  return s;
}

}  // namespace mast
