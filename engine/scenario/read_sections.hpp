#pragma once
// Internal to the loader: readers of the scenario's sections, each recording diagnostics with
// JSON paths. load_scenario.cpp drives them.

#include <nlohmann/json.hpp>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "scenario/json_object.hpp"
#include "scenario/assembly.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/scenario.hpp"
#include "scenario/validate.hpp"

namespace mast::detail {

/// A payload's or dispenser's place in the routing section.
struct Route {
  std::string path;  // of the routing entry
  std::string module, point;
  ResolvedPoint resolved;
  bool valid = false;
};
/// The routing section: payload and dispenser name -> route.
struct RoutingTable {
  std::map<std::string, Route> payloads, dispensers;
};

/// shapes: an array of convex shapes.
void read_shapes(const nlohmann::json* arr, const std::string& path, Diagnostics& diag,
                 std::vector<Shape>& out);
/// /upper_stage/modules.
void read_modules(JsonObject& us_obj, UpperStageSpec& us);
/// /routing: resolves every route against the modules' attachment points, and checks that
/// each point holds one body.
RoutingTable read_routing(const nlohmann::json* obj, Diagnostics& diag, const UpperStageSpec& us);
/// Routes that name no payload or dispenser.
void check_routes_used(const RoutingTable& t, const Scenario& sc, Diagnostics& diag);
/// No payload overlaps the structure or another payload at t = 0.
void check_overlaps(const Scenario& sc, Diagnostics& diag);

/// /simulation/environment/atmosphere: the density model and the space weather.
void read_atmosphere(JsonObject& env, AtmosphereSpec& spec);

/// /collision and /requirements.
void read_collision(JsonObject& top, Scenario& sc);

/// /dispersions: the Monte Carlo dispersions (after the payloads, whose names they match).
void read_dispersions(JsonObject& top, Scenario& sc);

/// /aocs: the AOCS section, inline or {"file": "..."} relative to base_dir.
void read_aocs(JsonObject& top, Scenario& sc, const std::string& base_dir,
               std::vector<LoadedFile>& files_read);

/// Parses the scenario's JSON text: duplicate keys are recorded in diag (with their paths) and
/// the document is still returned; a syntax error, a nesting deeper than 64 levels or a number
/// out of range records the error and returns false.
bool parse_document(const std::string& text, Diagnostics& diag, nlohmann::json& out);
/// Parses JSON as the scenario itself is parsed (duplicate keys, nesting and number limits),
/// reporting at prefix + the path inside the text.
bool parse_json_checked(const std::string& text, const std::string& prefix, Diagnostics& diag,
                        nlohmann::json& out);
/// "YYYY-MM-DDTHH:MM:SS[.fff]Z", a real calendar date -> Julian date (UTC).
bool parse_utc_epoch(const std::string& text, double& julian_date_utc);

/// The initial orbit of an `initial` object: `orbit` (elements) or `state_eci`; nullopt after
/// recording the errors.
std::optional<CartesianState> read_orbit(JsonObject& init, const EarthConstants& earth);

/// mass_kg, cog_body_m, moi_kgm2, poi_kgm2 of a body, dispenser or module.
void read_mass_properties(JsonObject& o, MassProperties& mp);

/// /dispensers: CubeSat dispensers mounted on the upper stage.
void read_dispensers(const nlohmann::json* arr, Diagnostics& diag, const RoutingTable& routes,
                     const UpperStageSpec& us, std::vector<DispenserSpec>& out);

/// /payloads/i/dispenser: resolves a CubeSat's slot into its attachment and rail.
void read_dispenser_ref(JsonObject& o, const std::vector<DispenserSpec>& dispensers,
                        PayloadSpec& p);
/// The attachment of a routed payload (its optional attachment object gives only the
/// payload-side interface point, orientation and interface radius).
void read_routed_attachment(JsonObject* a, const Route& r, const UpperStageSpec& us,
                            PayloadSpec& p);

/// /payloads/i/separation of an attached payload. t_sep_s may be absent when a separation
/// sequence gives it; returns whether the payload gave one.
bool read_separation(JsonObject& sep, PayloadSpec& p, const UpperStageSpec& us);

/// /separation_sequences: sets the payloads' t_sep_s; then checks that every attached payload
/// has a separation time, before the end time.
void read_sequences(const nlohmann::json* arr, Diagnostics& diag, Scenario& sc,
                    const std::vector<bool>& t_sep_given);

}  // namespace mast::detail
