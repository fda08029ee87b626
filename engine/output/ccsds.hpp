#pragma once
// CCSDS exports of a run (docs/ccsds.md): an Orbit Ephemeris Message (OEM, CCSDS 502.0-B-3,
// KVN) with one segment per body, and an Attitude Ephemeris Message (AEM, CCSDS 504.0-B-2,
// KVN) with one quaternion segment per body. Both state MAST's ECI frame as EME2000 about the
// Earth, with UTC epochs (the scenario's /epoch_utc, else J2000).

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace mast {

/// One body's sampled state, as trajectory.csv holds it.
struct CcsdsTrack {
  std::string name;
  std::vector<double> t_s;
  std::vector<Vec3> pos_eci_m, vel_eci_mps;
  std::vector<Quat> quat_body_to_eci;
};

/// What the messages' headers say.
struct CcsdsHeader {
  /// The epoch t = 0 (the scenario's /epoch_utc as the loader keeps it, a Julian date in TT;
  /// 2451545.0 = J2000 when the scenario has none).
  double epoch_julian_date_tt = 2451545.0;
  /// CREATION_DATE, UTC ("" = now).
  std::string creation_date_utc;
  std::string originator = "MAST";
  /// A COMMENT line of the header (the scenario's name), may be empty.
  std::string comment;
};

/// Microseconds of UTC since 1970-01-01T00:00:00 of the epoch plus t_s: the epoch is converted
/// with the loader's fixed TT - UTC of 69.184 s and rounded to the millisecond (the loader's
/// Julian date holds it to about 40 us), t_s rounded to the microsecond.
std::int64_t ccsds_utc_us(double epoch_julian_date_tt, double t_s);
/// A UTC time as CCSDS writes it: "YYYY-MM-DDThh:mm:ss.ffffff".
std::string ccsds_time_string(std::int64_t utc_us);
/// The current UTC time as ccsds_time_string writes it (seconds only).
std::string ccsds_now_utc();

/// The CREATION_DATE and ORIGINATOR lines both messages have after their version and COMMENT
/// lines.
std::string ccsds_creation_lines(const CcsdsHeader& h);
/// A segment's metadata from "\nMETA_START" through STOP_TIME: object, centre, the frame
/// lines given (each ending in a newline), UTC, and the first and last kept sample's epochs.
std::string ccsds_segment_meta(const CcsdsHeader& h, const CcsdsTrack& b,
                               const std::vector<std::size_t>& keep, const char* frame_lines);
/// The samples a message keeps out of t (ascending): the last of each run of equal times (the
/// end of a run may repeat an output time), so that epochs strictly increase.
std::vector<std::size_t> ccsds_distinct_samples(const std::vector<double>& t_s);

/// The OEM text: header, then per body META_START..META_STOP (OBJECT_NAME and OBJECT_ID the
/// body's name, CENTER_NAME EARTH, REF_FRAME EME2000, TIME_SYSTEM UTC, START_TIME and
/// STOP_TIME its first and last sample) and one line per sample: epoch, position (km),
/// velocity (km/s).
std::string ccsds_oem(const CcsdsHeader& h, const std::vector<CcsdsTrack>& bodies);
/// The AEM text: header, then per body META_START..META_STOP (REF_FRAME_A EME2000,
/// REF_FRAME_B SC_BODY_1, ATTITUDE_TYPE QUATERNION) and DATA_START..DATA_STOP with one line
/// per sample: epoch, Q1 Q2 Q3 QC. The quaternion (vector part first, scalar QC last, QC >= 0)
/// rotates EME2000 into the body frame: with q = (QC, Q1, Q2, Q3) the body coordinates of an
/// EME2000 vector v are q* v q (Hamilton products), i.e. q is MAST's quat_body_to_eci.
std::string ccsds_aem(const CcsdsHeader& h, const std::vector<CcsdsTrack>& bodies);

}  // namespace mast
