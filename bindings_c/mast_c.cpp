// The C ABI (bindings_c/include/mast/mast.h) over mast::Simulation. Every entry point checks
// its arguments, catches every exception and turns it into a status and a message.

#include "include/mast/mast.h"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <exception>
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/errors.hpp"
#include "core/frames.hpp"
#include "mast/version.hpp"
#include "mc/campaign.hpp"
#include "mc/dir_lock.hpp"
#include "mc/dispersion.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

static_assert(MAST_VERSION_NUMBER ==
                  MAST_VERSION_MAJOR * 10000 + MAST_VERSION_MINOR * 100 + MAST_VERSION_PATCH,
              "bindings_c/include/mast/mast.h: MAST_VERSION_NUMBER does not match the project");

struct mast_sim {
  // unique over the process's life (never reused, unlike an address): keys the messages
  std::uint64_t id = 0;
  std::shared_ptr<const mast::Scenario> scenario;
  std::unique_ptr<mast::Simulation> sim;
  bool failed = false;
  std::string failure;  // the numerical failure's message while failed
  std::size_t event_cursor = 0;
  // the detail texts of the events so far, formatted by the calls that advance the sim (a
  // const query never writes the handle); a deque: an element stays put until mast_reset
  std::deque<std::string> event_details;
  // the Monte Carlo draw the scenario was made with (MAST_CREATE_DISPERSED; seed 0 otherwise)
  mast::DrawRecord draw;
};

namespace {

using mast::Vec3;

std::atomic<std::uint64_t> g_next_sim_id{1};

// the messages of the calling thread's last call per handle (handle id -> message): a query
// writes only here, never to the handle. A map's node stays put, so the pointer mast_errmsg
// returned stays valid until this thread's next call on that handle (clear() keeps the
// buffer). Entries of destroyed handles are dropped by mast_destroy on its thread; a thread
// keeps at most kMaxMessages (the oldest handle's is dropped beyond).
constexpr std::size_t kMaxMessages = 4096;
thread_local std::map<std::uint64_t, std::string> t_messages;
// the size the whole text of this thread's last errbuf call needed (0 before any)
thread_local std::size_t t_errbuf_needed = 0;

// the status of a call, with its message stored for the calling thread and handle
mast_status fail(const mast_sim* s, mast_status st, const std::string& msg) {
  if (s == nullptr) return st;
  try {
    auto it = t_messages.find(s->id);
    if (it == t_messages.end()) {
      if (t_messages.size() >= kMaxMessages) t_messages.erase(t_messages.begin());
      t_messages.emplace(s->id, msg);
    } else {
      it->second = msg;
    }
  } catch (...) {
    // out of memory for the message: the status still tells
  }
  return st;
}

mast_status ok(const mast_sim* s) {
  auto it = t_messages.find(s->id);
  if (it != t_messages.end()) it->second.clear();
  return MAST_OK;
}

// after a call that may have added events: their detail texts (formatted once, here)
void sync_event_details(mast_sim* s) {
  const auto& ev = s->sim->events();
  while (s->event_details.size() < ev.size())
    s->event_details.push_back(mast::event_detail(ev[s->event_details.size()]));
}

// runs f, turning every exception into a status; f returns a status itself
template <class F>
mast_status guarded(const mast_sim* s, const char* fn, F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    return fail(s, MAST_ERROR, std::string(fn) + ": out of memory");
  } catch (const std::exception& e) {
    return fail(s, MAST_ERROR, std::string(fn) + ": " + e.what());
  } catch (...) {
    return fail(s, MAST_ERROR, std::string(fn) + ": unknown error");
  }
}

bool finite3(const double* v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

void copy3(const Vec3& v, double* out) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}

void write_errbuf(char* buf, std::size_t size, const std::string& text) {
  t_errbuf_needed = text.size() + 1;
  if (buf == nullptr || size == 0) return;
  const std::size_t n = std::min(text.size(), size - 1);
  std::memcpy(buf, text.data(), n);
  buf[n] = '\0';
}

int32_t event_kind_value(mast::EventKind k) {
  using K = mast::EventKind;
  switch (k) {
    case K::kSeparationCommand:
      return MAST_EVENT_SEPARATION_COMMAND;
    case K::kJointDestroyed:
      return MAST_EVENT_JOINT_DESTROYED;
    case K::kActuatorStart:
      return MAST_EVENT_ACTUATOR_START;
    case K::kActuatorEnd:
      return MAST_EVENT_ACTUATOR_END;
    case K::kRailExit:
      return MAST_EVENT_RAIL_EXIT;
    case K::kFreeFlight:
      return MAST_EVENT_FREE_FLIGHT;
    case K::kAttitudeMode:
      return MAST_EVENT_ATTITUDE_MODE;
    case K::kManoeuvreStart:
      return MAST_EVENT_MANOEUVRE_START;
    case K::kManoeuvreEnd:
      return MAST_EVENT_MANOEUVRE_END;
    case K::kCollision:
      return MAST_EVENT_COLLISION;
  }
  return -1;
}

// common checks of a query: a handle, an output pointer
#define MAST_CHECK_SIM(s)                                                      \
  do {                                                                         \
    if ((s) == nullptr) return MAST_INVALID_ARGUMENT;                          \
  } while (0)
#define MAST_CHECK_OUT(s, p, fn)                                               \
  do {                                                                         \
    if ((p) == nullptr)                                                        \
      return fail((s), MAST_INVALID_ARGUMENT, std::string(fn) + ": " #p " is NULL"); \
  } while (0)

mast_status check_index(const mast_sim* s, const char* fn, const char* what, int32_t k,
                        std::size_t count) {
  if (k < 0 || static_cast<std::size_t>(k) >= count)
    return fail(s, MAST_OUT_OF_RANGE,
                std::string(fn) + ": " + what + " " + std::to_string(k) + " is outside 0.." +
                    std::to_string(static_cast<long long>(count) - 1));
  return MAST_OK;
}

mast_status check_body(const mast_sim* s, const char* fn, int32_t index) {
  return check_index(s, fn, "body", index, static_cast<std::size_t>(s->sim->body_count()));
}

// the sim is failed until mast_reset; the call reports why
mast_status mark_failed(mast_sim* s, const char* fn, const std::string& why) {
  s->failed = true;
  s->failure = why;
  return fail(s, MAST_NUMERICAL_FAILURE, std::string(fn) + ": " + why);
}

// runs a call that advances the sim: refused when failed, a numerical failure makes it failed
template <class F>
mast_status advancing(mast_sim* s, const char* fn, F&& f) {
  if (s->failed)
    return fail(s, MAST_FAILED_STATE,
                std::string(fn) + ": the sim failed numerically (" + s->failure +
                    "); call mast_reset");
  const mast_status st = guarded(s, fn, [&]() -> mast_status {
    try {
      return f();
    } catch (const mast::NumericalFailure& e) {
      return mark_failed(s, fn, e.what());
    } catch (const mast::OdeError& e) {
      return mark_failed(s, fn, std::string("ODE: ") + e.what());
    }
  });
  try {
    sync_event_details(s);
  } catch (...) {
    return fail(s, MAST_ERROR, std::string(fn) + ": out of memory");
  }
  return st;
}

// reads a caller's options struct of layout T: struct_size at least min_size (the size of the
// struct's first version, 0.2.0: sizeof(T) today; a later minor version that appends fields
// keeps accepting that size), larger only if the bytes beyond sizeof(T) are zero (the fields
// of a newer header left unset)
template <class T>
bool read_options(const T* in, std::size_t min_size, T& out, std::string& err, const char* what) {
  out = T{};
  if (in == nullptr) return true;
  const std::size_t size = in->struct_size;
  if (size < min_size) {
    err = std::string(what) + ".struct_size is " + std::to_string(size) + ", must be sizeof(struct " +
          what + ") (" + std::to_string(sizeof(T)) + ")";
    return false;
  }
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(in);
  for (std::size_t i = sizeof(T); i < size; ++i)
    if (bytes[i] != 0) {
      err = std::string(what) + ": fields of a newer mast.h (struct_size " + std::to_string(size) +
            ") that this library (" MAST_VERSION_STRING ") does not know are set";
      return false;
    }
  std::memcpy(&out, in, std::min(size, sizeof(T)));
  return true;
}

// a scenario's load errors, one per line, for an errbuf
std::string load_errors_text(const mast::LoadResult& r) {
  std::string text;
  for (const mast::Diagnostic& d : r.errors) text += mast::format_diagnostic(d) + "\n";
  return text.empty() ? "the scenario does not load\n" : text;
}

// the 0.2.0 size of mast_create_options (before base_dir)
constexpr std::size_t kCreateOptions020 = offsetof(mast_create_options, base_dir);

mast_status create(mast::LoadResult (*load)(const std::string&, const std::string&),
                   const std::string& input, const mast_create_options* options, mast_sim** out,
                   char* errbuf, std::size_t errbuf_size) {
  mast_create_options opt;
  std::string err;
  if (!read_options(options, kCreateOptions020, opt, err, "mast_create_options")) {
    write_errbuf(errbuf, errbuf_size, err);
    return MAST_INVALID_ARGUMENT;
  }
  if (opt.flags & ~(MAST_CREATE_DISPERSED | MAST_CREATE_HOST_DRIVEN)) {
    write_errbuf(errbuf, errbuf_size, "mast_create_options.flags: unknown bits " + std::to_string(opt.flags));
    return MAST_INVALID_ARGUMENT;
  }
  if ((opt.flags & MAST_CREATE_DISPERSED) && opt.run < 0) {
    write_errbuf(errbuf, errbuf_size, "mast_create_options.run must be >= 0 (got " + std::to_string(opt.run) + ")");
    return MAST_INVALID_ARGUMENT;
  }
  const mast::LoadResult r = load(input, opt.base_dir != nullptr ? opt.base_dir : "");
  if (!r.ok()) {
    write_errbuf(errbuf, errbuf_size, load_errors_text(r));
    return MAST_INVALID_SCENARIO;
  }
  auto h = std::make_unique<mast_sim>();
  h->id = g_next_sim_id.fetch_add(1);
  h->scenario = r.scenario;
  if (opt.flags & MAST_CREATE_DISPERSED) {
    try {
      h->scenario = mast::apply_dispersions(*r.scenario, opt.seed, opt.run, h->draw);
    } catch (const mast::DispersionError& e) {
      write_errbuf(errbuf, errbuf_size, std::string("run ") + std::to_string(opt.run) + ": " + e.what());
      return MAST_INVALID_SCENARIO;
    }
  }
  try {
    h->sim = std::make_unique<mast::Simulation>(h->scenario);
    if (opt.flags & MAST_CREATE_HOST_DRIVEN) h->sim->set_host_driven(true);
  } catch (const mast::NumericalFailure& e) {
    write_errbuf(errbuf, errbuf_size, std::string("numerical failure at t = 0: ") + e.what());
    return MAST_NUMERICAL_FAILURE;
  }
  sync_event_details(h.get());
  *out = h.release();
  write_errbuf(errbuf, errbuf_size, "");
  return MAST_OK;
}

// runs a call without a handle (create, batch Monte Carlo), every exception turned into
// MAST_ERROR with its message in errbuf
template <class F>
mast_status errbuf_guarded(char* errbuf, std::size_t errbuf_size, F&& f) {
  // a buffer of no bytes cannot even hold the NUL
  if (errbuf != nullptr && errbuf_size == 0) {
    t_errbuf_needed = 0;
    return MAST_INVALID_ARGUMENT;
  }
  try {
    return f();
  } catch (const std::exception& e) {
    write_errbuf(errbuf, errbuf_size, std::string("internal error: ") + e.what());
  } catch (...) {
    write_errbuf(errbuf, errbuf_size, "internal error");
  }
  return MAST_ERROR;
}

}  // namespace

extern "C" {

MAST_API int32_t mast_version_number(void) {
  return MAST_VERSION_MAJOR * 10000 + MAST_VERSION_MINOR * 100 + MAST_VERSION_PATCH;
}

MAST_API const char* mast_version_string(void) { return MAST_VERSION_STRING; }

MAST_API const char* mast_status_name(mast_status status) {
  switch (status) {
    case MAST_OK:
      return "MAST_OK";
    case MAST_ERROR:
      return "MAST_ERROR";
    case MAST_INVALID_ARGUMENT:
      return "MAST_INVALID_ARGUMENT";
    case MAST_INVALID_SCENARIO:
      return "MAST_INVALID_SCENARIO";
    case MAST_NUMERICAL_FAILURE:
      return "MAST_NUMERICAL_FAILURE";
    case MAST_NOT_FOUND:
      return "MAST_NOT_FOUND";
    case MAST_OUT_OF_RANGE:
      return "MAST_OUT_OF_RANGE";
    case MAST_FAILED_STATE:
      return "MAST_FAILED_STATE";
    case MAST_NOT_ATTACHED:
      return "MAST_NOT_ATTACHED";
    case MAST_WRONG_MODE:
      return "MAST_WRONG_MODE";
    case MAST_CANCELLED:
      return "MAST_CANCELLED";
    case MAST_IO_ERROR:
      return "MAST_IO_ERROR";
    case MAST_HOST_STATE_NEEDED:
      return "MAST_HOST_STATE_NEEDED";
  }
  return "MAST_UNKNOWN";
}

namespace {

mast::LoadResult load_text(const std::string& text, const std::string& base_dir) {
  return mast::load_scenario_text(text, base_dir);
}
mast::LoadResult load_file(const std::string& path, const std::string& base_dir) {
  return mast::load_scenario_file(path, base_dir);
}

// the four create calls: out and the input checked, then the scenario loaded (load_scenario_text
// or load_scenario_file) and the simulation built with the options
mast_status create_from(const char* fn, const char* input, const char* input_name,
                        mast::LoadResult (*load)(const std::string&, const std::string&),
                        const mast_create_options* options, mast_sim** out, char* errbuf,
                        std::size_t errbuf_size) {
  return errbuf_guarded(errbuf, errbuf_size, [&]() -> mast_status {
    if (out == nullptr) {
      write_errbuf(errbuf, errbuf_size, std::string(fn) + ": out is NULL");
      return MAST_INVALID_ARGUMENT;
    }
    *out = nullptr;
    if (input == nullptr) {
      write_errbuf(errbuf, errbuf_size, std::string(fn) + ": " + input_name + " is NULL");
      return MAST_INVALID_ARGUMENT;
    }
    return create(load, input, options, out, errbuf, errbuf_size);
  });
}

}  // namespace

MAST_API mast_status mast_create_from_json(const char* json_text, mast_sim** out, char* errbuf,
                                           size_t errbuf_size) {
  return create_from("mast_create_from_json", json_text, "json_text", load_text, nullptr, out,
                     errbuf, errbuf_size);
}

MAST_API mast_status mast_create_from_file(const char* path, mast_sim** out, char* errbuf,
                                           size_t errbuf_size) {
  return create_from("mast_create_from_file", path, "path", load_file, nullptr, out, errbuf,
                     errbuf_size);
}

MAST_API mast_status mast_create_from_json_ex(const char* json_text,
                                              const struct mast_create_options* options,
                                              mast_sim** out, char* errbuf, size_t errbuf_size) {
  return create_from("mast_create_from_json_ex", json_text, "json_text", load_text, options, out,
                     errbuf, errbuf_size);
}

MAST_API mast_status mast_create_from_file_ex(const char* path,
                                              const struct mast_create_options* options,
                                              mast_sim** out, char* errbuf, size_t errbuf_size) {
  return create_from("mast_create_from_file_ex", path, "path", load_file, options, out, errbuf,
                     errbuf_size);
}

MAST_API mast_status mast_dispersion_count(const mast_sim* sim, int32_t* count) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, count, "mast_dispersion_count");
  *count = static_cast<int32_t>(sim->draw.values.size());
  return ok(sim);
}

MAST_API mast_status mast_dispersion(const mast_sim* sim, int32_t k, const char** name,
                                     double* value) {
  MAST_CHECK_SIM(sim);
  const auto& v = sim->draw.values;
  if (mast_status st = check_index(sim, "mast_dispersion", "dispersed value", k, v.size())) return st;
  if (name != nullptr) *name = v[static_cast<std::size_t>(k)].first.c_str();
  if (value != nullptr) *value = v[static_cast<std::size_t>(k)].second;
  return ok(sim);
}

MAST_API mast_status mast_run_seed(const mast_sim* sim, uint64_t* seed) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, seed, "mast_run_seed");
  *seed = sim->draw.seed;
  return ok(sim);
}

MAST_API size_t mast_errbuf_needed(void) { return t_errbuf_needed; }

MAST_API void mast_destroy(mast_sim* sim) {
  if (sim == nullptr) return;
  t_messages.erase(sim->id);
  try {
    delete sim;
  } catch (...) {
    // a destructor that throws: nothing more can be done
  }
}

MAST_API const char* mast_errmsg(const mast_sim* sim) {
  if (sim == nullptr) return "sim is NULL";
  const auto it = t_messages.find(sim->id);
  return it == t_messages.end() ? "" : it->second.c_str();
}

MAST_API mast_status mast_reset(mast_sim* sim) {
  MAST_CHECK_SIM(sim);
  return guarded(sim, "mast_reset", [&]() -> mast_status {
    sim->failed = false;
    sim->event_cursor = 0;
    sim->event_details.clear();
    try {
      sim->sim->reset();
    } catch (const mast::NumericalFailure& e) {
      return mark_failed(sim, "mast_reset", e.what());
    }
    sync_event_details(sim);
    return ok(sim);
  });
}

MAST_API mast_status mast_step(mast_sim* sim, int32_t n) {
  MAST_CHECK_SIM(sim);
  if (n < 0) return fail(sim, MAST_INVALID_ARGUMENT, "mast_step: n must be >= 0 (got " + std::to_string(n) + ")");
  return advancing(sim, "mast_step", [&]() -> mast_status {
    for (int32_t i = 0; i < n && !sim->sim->finished(); ++i) {
      const double t0 = sim->sim->time_s();
      if (sim->sim->host_driven() && t0 >= sim->sim->prescribed_until_s()) {
        if (i > 0) break;
        return fail(sim, MAST_HOST_STATE_NEEDED,
                    "mast_step: host-driven mode: the upper stage's motion is prescribed up to " +
                        std::to_string(sim->sim->prescribed_until_s()) +
                        " s, the current time; call mast_set_upper_stage_state first");
      }
      sim->sim->step();
    }
    return ok(sim);
  });
}

MAST_API mast_status mast_advance_to(mast_sim* sim, double t_s) {
  MAST_CHECK_SIM(sim);
  if (!std::isfinite(t_s)) return fail(sim, MAST_INVALID_ARGUMENT, "mast_advance_to: t_s is not finite");
  if (t_s < sim->sim->time_s())
    return fail(sim, MAST_OUT_OF_RANGE,
                "mast_advance_to: t_s = " + std::to_string(t_s) +
                    " s is before the current time " + std::to_string(sim->sim->time_s()) + " s");
  if (sim->sim->host_driven() &&
      std::min(t_s, sim->scenario->sim.t_end_s) > sim->sim->prescribed_until_s())
    return fail(sim, MAST_OUT_OF_RANGE,
                "mast_advance_to: t_s = " + std::to_string(t_s) +
                    " s is beyond the upper stage's last prescribed time " +
                    std::to_string(sim->sim->prescribed_until_s()) +
                    " s (host-driven mode: call mast_set_upper_stage_state first)");
  return advancing(sim, "mast_advance_to", [&]() -> mast_status {
    sim->sim->advance_to(t_s);
    return ok(sim);
  });
}

MAST_API mast_status mast_time(const mast_sim* sim, double* t_s) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, t_s, "mast_time");
  *t_s = sim->sim->time_s();
  return ok(sim);
}

MAST_API mast_status mast_end_time(const mast_sim* sim, double* t_end_s) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, t_end_s, "mast_end_time");
  *t_end_s = sim->scenario->sim.t_end_s;
  return ok(sim);
}

MAST_API mast_status mast_finished(const mast_sim* sim, int32_t* finished) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, finished, "mast_finished");
  *finished = sim->sim->finished() ? 1 : 0;
  return ok(sim);
}

MAST_API mast_status mast_stopped_by_collision(const mast_sim* sim, int32_t* stopped) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, stopped, "mast_stopped_by_collision");
  *stopped = sim->sim->stopped_by_collision() ? 1 : 0;
  return ok(sim);
}

MAST_API mast_status mast_failed(const mast_sim* sim, int32_t* failed) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, failed, "mast_failed");
  *failed = sim->failed ? 1 : 0;
  return ok(sim);
}

MAST_API mast_status mast_body_count(const mast_sim* sim, int32_t* count) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, count, "mast_body_count");
  *count = sim->sim->body_count();
  return ok(sim);
}

MAST_API mast_status mast_body_index(const mast_sim* sim, const char* name, int32_t* index) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, name, "mast_body_index");
  MAST_CHECK_OUT(sim, index, "mast_body_index");
  return guarded(sim, "mast_body_index", [&]() -> mast_status {
    const int i = sim->sim->body_index(name);
    if (i < 0) {
      *index = -1;
      return fail(sim, MAST_NOT_FOUND, std::string("mast_body_index: no body named \"") + name + "\"");
    }
    *index = i;
    return ok(sim);
  });
}

MAST_API mast_status mast_body_name(const mast_sim* sim, int32_t index, const char** name) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, name, "mast_body_name");
  if (mast_status st = check_body(sim, "mast_body_name", index)) return st;
  *name = sim->sim->body_name(index).c_str();
  return ok(sim);
}

MAST_API mast_status mast_body_state(const mast_sim* sim, int32_t index, struct mast_body_state* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_body_state");
  if (mast_status st = check_body(sim, "mast_body_state", index)) return st;
  return guarded(sim, "mast_body_state", [&]() -> mast_status {
    const mast::BodyStateEci s = sim->sim->body_state_eci(index);
    copy3(s.pos_eci_m, out->pos_eci_m);
    copy3(s.vel_eci_mps, out->vel_eci_mps);
    out->quat_body_to_eci_wxyz[0] = s.quat_body_to_eci.w();
    out->quat_body_to_eci_wxyz[1] = s.quat_body_to_eci.x();
    out->quat_body_to_eci_wxyz[2] = s.quat_body_to_eci.y();
    out->quat_body_to_eci_wxyz[3] = s.quat_body_to_eci.z();
    copy3(s.rate_body_radps, out->rate_body_radps);
    return ok(sim);
  });
}

MAST_API mast_status mast_body_states(const mast_sim* sim, int32_t n, double* states) {
  MAST_CHECK_SIM(sim);
  const int32_t count = sim->sim->body_count();
  if (n < 0 || n > count)
    return fail(sim, MAST_OUT_OF_RANGE,
                "mast_body_states: n = " + std::to_string(n) + " is outside 0.." +
                    std::to_string(count) + " (the body count)");
  if (n > 0 && states == nullptr)
    return fail(sim, MAST_INVALID_ARGUMENT, "mast_body_states: states is NULL");
  return guarded(sim, "mast_body_states", [&]() -> mast_status {
    for (int32_t i = 0; i < n; ++i) {
      const mast::BodyStateEci s = sim->sim->body_state_eci(i);
      double* row = states + static_cast<std::ptrdiff_t>(i) * MAST_STATE_COLUMNS;
      copy3(s.pos_eci_m, row + MAST_STATE_POS_ECI_M);
      copy3(s.vel_eci_mps, row + MAST_STATE_VEL_ECI_MPS);
      double* q = row + MAST_STATE_QUAT_BODY_TO_ECI_WXYZ;
      q[0] = s.quat_body_to_eci.w();
      q[1] = s.quat_body_to_eci.x();
      q[2] = s.quat_body_to_eci.y();
      q[3] = s.quat_body_to_eci.z();
      copy3(s.rate_body_radps, row + MAST_STATE_RATE_BODY_RADPS);
    }
    return ok(sim);
  });
}

MAST_API mast_status mast_body_state_lvlh(const mast_sim* sim, int32_t index,
                                          struct mast_body_state_lvlh* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_body_state_lvlh");
  if (mast_status st = check_body(sim, "mast_body_state_lvlh", index)) return st;
  return guarded(sim, "mast_body_state_lvlh", [&]() -> mast_status {
    const mast::BodyStateEci us = sim->sim->body_state_eci(0);
    const mast::BodyStateEci b = sim->sim->body_state_eci(index);
    const mast::Mat3 c = mast::dcm_lvlh_to_eci(us.pos_eci_m, us.vel_eci_mps);
    const Vec3 w = mast::lvlh_rate_eci_radps(us.pos_eci_m, us.vel_eci_mps);
    const Vec3 r = b.pos_eci_m - us.pos_eci_m;
    const Vec3 v = b.vel_eci_mps - us.vel_eci_mps;
    copy3(c.transpose() * r, out->pos_lvlh_m);
    copy3(c.transpose() * (v - w.cross(r)), out->vel_lvlh_mps);
    return ok(sim);
  });
}

MAST_API mast_status mast_event_count(const mast_sim* sim, int32_t* count) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, count, "mast_event_count");
  *count = static_cast<int32_t>(sim->sim->events().size());
  return ok(sim);
}

static void fill_event(const mast_sim* sim, std::size_t k, struct mast_event* out) {
  const mast::Event& e = sim->sim->events()[k];
  out->t_s = e.t_s;
  out->kind = event_kind_value(e.kind);
  out->body = e.body;
  out->other = e.other;
  out->kind_name = mast::event_kind_name(e.kind);
  // formatted by the call that added the event (sync_event_details)
  out->detail = k < sim->event_details.size() ? sim->event_details[k].c_str() : "";
}

MAST_API mast_status mast_event(const mast_sim* sim, int32_t k, struct mast_event* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_event");
  const auto& ev = sim->sim->events();
  if (mast_status st = check_index(sim, "mast_event", "event", k, ev.size())) return st;
  return guarded(sim, "mast_event", [&]() -> mast_status {
    fill_event(sim, static_cast<std::size_t>(k), out);
    return ok(sim);
  });
}

MAST_API mast_status mast_next_event(mast_sim* sim, struct mast_event* out, int32_t* got) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_next_event");
  MAST_CHECK_OUT(sim, got, "mast_next_event");
  return guarded(sim, "mast_next_event", [&]() -> mast_status {
    const auto& ev = sim->sim->events();
    *got = 0;
    if (sim->event_cursor < ev.size()) {
      fill_event(sim, sim->event_cursor++, out);
      *got = 1;
    }
    return ok(sim);
  });
}

MAST_API mast_status mast_separation_count(const mast_sim* sim, int32_t* count) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, count, "mast_separation_count");
  *count = static_cast<int32_t>(sim->sim->separations().size());
  return ok(sim);
}

MAST_API mast_status mast_separation(const mast_sim* sim, int32_t k, struct mast_separation* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_separation");
  const auto& seps = sim->sim->separations();
  if (mast_status st = check_index(sim, "mast_separation", "separation", k, seps.size()))
    return st;
  const mast::SeparationResult& r = seps[static_cast<std::size_t>(k)];
  std::memset(out, 0, sizeof *out);
  out->body = r.body;
  out->t_command_s = r.t_command_s;
  out->t_release_s = r.t_release_s;
  out->t_free_s = r.t_free_s;
  out->t_rail_exit_s = r.t_rail_exit_s;
  copy3(r.rel_vel_eci_mps, out->rel_vel_eci_mps);
  copy3(r.rel_vel_attachment_mps, out->rel_vel_attachment_mps);
  copy3(r.rate_body_radps, out->rate_body_radps);
  copy3(r.rate_rel_body_radps, out->rate_rel_body_radps);
  out->attachment_drift_m = r.attachment_drift_m;
  return ok(sim);
}

MAST_API mast_status mast_pair_count(const mast_sim* sim, int32_t* count) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, count, "mast_pair_count");
  *count = static_cast<int32_t>(sim->sim->clearance().pairs().size());
  return ok(sim);
}

MAST_API mast_status mast_pair(const mast_sim* sim, int32_t k, struct mast_pair* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_pair");
  const auto& pairs = sim->sim->clearance().pairs();
  if (mast_status st = check_index(sim, "mast_pair", "pair", k, pairs.size())) return st;
  const mast::PairState& p = pairs[static_cast<std::size_t>(k)];
  std::memset(out, 0, sizeof *out);
  out->body_a = p.a;
  out->body_b = p.b;
  out->active = p.active ? 1 : 0;
  out->flags = p.flags;
  out->cog_distance_m = p.cog_distance_m;
  out->surface_distance_m = p.surface_distance_m;
  out->surface_exact = p.surface_exact ? 1 : 0;
  out->range_rate_mps = p.range_rate_mps;
  out->min_surface_m = p.min_surface_m;
  out->t_min_surface_s = p.t_min_surface_s;
  out->min_cog_m = p.min_cog_m;
  out->t_min_cog_s = p.t_min_cog_s;
  return ok(sim);
}

MAST_API mast_status mast_joint_load_count(const mast_sim* sim, int32_t* count) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, count, "mast_joint_load_count");
  *count = static_cast<int32_t>(sim->sim->joint_loads().size());
  return ok(sim);
}

MAST_API mast_status mast_joint_load(const mast_sim* sim, int32_t k, struct mast_joint_load* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_joint_load");
  const auto& loads = sim->sim->joint_loads();
  if (mast_status st = check_index(sim, "mast_joint_load", "joint load", k, loads.size()))
    return st;
  const mast::JointLoadSample& j = loads[static_cast<std::size_t>(k)];
  out->t_s = j.t_s;
  out->body = j.body;
  out->joint_active = j.joint_active ? 1 : 0;
  copy3(j.force_body_n, out->force_body_n);
  copy3(j.torque_interface_body_nm, out->torque_interface_body_nm);
  return ok(sim);
}

MAST_API mast_status mast_separate_now(mast_sim* sim, int32_t body) {
  MAST_CHECK_SIM(sim);
  if (mast_status st = check_body(sim, "mast_separate_now", body)) return st;
  return advancing(sim, "mast_separate_now", [&]() -> mast_status {
    if (!sim->sim->command_separation(body))
      return fail(sim, MAST_NOT_ATTACHED,
                  "mast_separate_now: body " + std::to_string(body) + " (" +
                      sim->sim->body_name(body) + ") is not an attached payload");
    return ok(sim);
  });
}

namespace {

// mast_apply_host_force and mast_apply_host_load_eci: the torque in the body's axes or ECI's
mast_status apply_host_load(mast_sim* sim, const char* fn, int32_t body, const double* force_eci_n,
                            const double* torque, bool torque_eci) {
  MAST_CHECK_SIM(sim);
  if (mast_status st = check_body(sim, fn, body)) return st;
  if ((force_eci_n != nullptr && !finite3(force_eci_n)) || (torque != nullptr && !finite3(torque)))
    return fail(sim, MAST_INVALID_ARGUMENT, std::string(fn) + ": a component is not finite");
  if (body == 0 && sim->sim->host_driven())
    return fail(sim, MAST_WRONG_MODE,
                std::string(fn) + ": the upper stage is prescribed by the host (host-driven mode)");
  return advancing(sim, fn, [&]() -> mast_status {
    const Vec3 f = force_eci_n ? Vec3(force_eci_n[0], force_eci_n[1], force_eci_n[2]) : Vec3::Zero();
    Vec3 t = torque ? Vec3(torque[0], torque[1], torque[2]) : Vec3::Zero();
    // held in the body's axes over the step (its attitude now is the step's start)
    if (torque_eci) t = sim->sim->body_state_eci(body).quat_body_to_eci.conjugate() * t;
    sim->sim->add_host_load(body, f, t);
    return ok(sim);
  });
}

}  // namespace

MAST_API mast_status mast_apply_host_force(mast_sim* sim, int32_t body, const double force_eci_n[3],
                                           const double torque_body_nm[3]) {
  return apply_host_load(sim, "mast_apply_host_force", body, force_eci_n, torque_body_nm, false);
}

MAST_API mast_status mast_apply_host_load_eci(mast_sim* sim, int32_t body,
                                              const double force_eci_n[3],
                                              const double torque_eci_nm[3]) {
  return apply_host_load(sim, "mast_apply_host_load_eci", body, force_eci_n, torque_eci_nm, true);
}

MAST_API mast_status mast_set_upper_stage_state(mast_sim* sim, double t_s,
                                                const struct mast_body_state* state) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, state, "mast_set_upper_stage_state");
  if (!sim->sim->host_driven())
    return fail(sim, MAST_WRONG_MODE,
                "mast_set_upper_stage_state: the sim is not in host-driven mode (create it with "
                "MAST_CREATE_HOST_DRIVEN)");
  bool finite = std::isfinite(t_s) && finite3(state->pos_eci_m) && finite3(state->vel_eci_mps) &&
                finite3(state->rate_body_radps);
  for (double q : state->quat_body_to_eci_wxyz) finite = finite && std::isfinite(q);
  if (!finite)
    return fail(sim, MAST_INVALID_ARGUMENT, "mast_set_upper_stage_state: a number is not finite");
  if (t_s < sim->sim->time_s())
    return fail(sim, MAST_OUT_OF_RANGE,
                "mast_set_upper_stage_state: t_s = " + std::to_string(t_s) +
                    " s is before the current time " + std::to_string(sim->sim->time_s()) + " s");
  const double* q = state->quat_body_to_eci_wxyz;
  const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(qn - 1.0) > 1e-6)
    return fail(sim, MAST_INVALID_ARGUMENT,
                "mast_set_upper_stage_state: quat_body_to_eci_wxyz has norm " + std::to_string(qn) +
                    ", must be 1 within 1e-6");
  return advancing(sim, "mast_set_upper_stage_state", [&]() -> mast_status {
    mast::BodyStateEci s;
    s.pos_eci_m = Vec3(state->pos_eci_m[0], state->pos_eci_m[1], state->pos_eci_m[2]);
    s.vel_eci_mps = Vec3(state->vel_eci_mps[0], state->vel_eci_mps[1], state->vel_eci_mps[2]);
    s.quat_body_to_eci = mast::Quat(q[0], q[1], q[2], q[3]);
    s.rate_body_radps = Vec3(state->rate_body_radps[0], state->rate_body_radps[1], state->rate_body_radps[2]);
    sim->sim->prescribe_upper_stage(t_s, s);
    return ok(sim);
  });
}

MAST_API mast_status mast_host_driven(const mast_sim* sim, int32_t* on, double* until_s) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, on, "mast_host_driven");
  *on = sim->sim->host_driven() ? 1 : 0;
  if (until_s != nullptr) *until_s = sim->sim->prescribed_until_s();
  return ok(sim);
}

MAST_API mast_status mast_host_reaction(const mast_sim* sim, struct mast_host_reaction* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_host_reaction");
  std::memset(out, 0, sizeof *out);
  out->t1_s = sim->sim->time_s();
  out->t0_s = out->t1_s;
  if (!sim->sim->host_driven()) return ok(sim);
  const mast::HostReaction& r = sim->sim->host_reaction();
  out->t0_s = r.t0_s;
  copy3(r.impulse_ns, out->impulse_eci_ns);
  copy3(r.angular_impulse_nms, out->angular_impulse_eci_nms);
  copy3(r.drag_impulse_ns, out->drag_impulse_eci_ns);
  copy3(r.last_force_n, out->last_force_eci_n);
  copy3(r.last_torque_nm, out->last_torque_eci_nm);
  out->last_dt_s = r.last_dt_s;
  return ok(sim);
}

MAST_API mast_status mast_aocs_command(const mast_sim* sim, struct mast_aocs_command* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_aocs_command");
  std::memset(out, 0, sizeof *out);
  out->t_next_tick_s = -1.0;
  out->t_burn_end_s = -1.0;
  if (!sim->scenario->aocs.enabled) return ok(sim);
  copy3(sim->sim->aocs_torque_body_nm(), out->torque_body_nm);
  copy3(sim->sim->thrust_from_now_eci_n(), out->thrust_eci_n);
  const double tick = sim->sim->next_aocs_tick_s();
  out->t_next_tick_s = std::isfinite(tick) ? tick : -1.0;
  out->t_burn_end_s = sim->sim->burn_end_s();
  return ok(sim);
}

MAST_API mast_status mast_body_mass(const mast_sim* sim, int32_t index, struct mast_body_mass* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_body_mass");
  if (mast_status st = check_body(sim, "mast_body_mass", index)) return st;
  std::memset(out, 0, sizeof *out);
  const mast::MassProperties& mp = sim->sim->body_mass(index);
  out->mass_kg = mp.mass_kg;
  copy3(mp.cog_body_m, out->cog_body_m);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out->inertia_cog_body_kgm2[3 * i + j] = mp.inertia_cog_kgm2(i, j);
  switch (sim->sim->payload_phase(index)) {
    case mast::PayloadPhase::kComposite:
      out->phase = MAST_PHASE_COMPOSITE;
      break;
    case mast::PayloadPhase::kJointed:
      out->phase = MAST_PHASE_JOINTED;
      break;
    case mast::PayloadPhase::kReleased:
      out->phase = MAST_PHASE_RELEASED;
      break;
    case mast::PayloadPhase::kFree:
      out->phase = MAST_PHASE_FREE;
      break;
  }
  if (index == 0) out->phase = MAST_PHASE_COMPOSITE;
  return ok(sim);
}

MAST_API mast_status mast_environment(const mast_sim* sim, struct mast_environment* out) {
  MAST_CHECK_SIM(sim);
  MAST_CHECK_OUT(sim, out, "mast_environment");
  std::memset(out, 0, sizeof *out);
  const mast::SimulationSpec& spec = sim->scenario->sim;
  const mast::EarthConstants& e = spec.gravity.earth;
  out->mu_m3ps2 = e.mu_m3ps2;
  out->earth_radius_m = e.radius_m;
  out->j2 = e.j2;
  out->j3 = e.j3;
  out->earth_rate_radps = e.rotation_rate_radps;
  switch (spec.gravity.model) {
    case mast::GravityModel::kNone:
      out->gravity_model = MAST_GRAVITY_NONE;
      break;
    case mast::GravityModel::kPointMass:
      out->gravity_model = MAST_GRAVITY_POINT_MASS;
      break;
    case mast::GravityModel::kJ2:
      out->gravity_model = MAST_GRAVITY_J2;
      break;
    case mast::GravityModel::kJ3:
      out->gravity_model = MAST_GRAVITY_J3;
      break;
  }
  out->drag = spec.drag ? 1 : 0;
  return ok(sim);
}

}  // extern "C"

namespace {

// the files a campaign writes (as `mast mc`: cli/out_dir.cpp), and their temporaries
bool is_campaign_output(const std::string& f) {
  for (const char* n : {"campaign.json", "runs.csv", "mc_summary.json"}) {
    const std::string name = n;
    if (f == name || f == name + ".part" || f.rfind(name + ".tmp.", 0) == 0) return true;
  }
  return false;
}

// resume = 0: an out_dir with a previous campaign's outputs is refused unless force (then
// those files, only those, are removed); "" when ready, else why not
std::string prepare_campaign_dir(const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (is_campaign_output(e.path().filename().string())) found.push_back(e.path());
  std::sort(found.begin(), found.end());
  if (found.empty()) return "";
  if (!force) {
    std::string list;
    for (const fs::path& p : found) list += (list.empty() ? "" : ", ") + p.filename().string();
    return dir + " holds the outputs of a previous campaign (" + list +
           "); set resume = 1 to continue it or force = 1 to replace them, or choose another "
           "out_dir";
  }
  for (const fs::path& p : found) {
    fs::remove(p, ec);
    if (ec) return "cannot remove " + p.string() + ": " + ec.message();
  }
  return "";
}

// a batch Monte Carlo run over mast::run_campaign (the code of `mast mc`)
mast_status mc_run(mast::LoadResult (*load)(const std::string&, const std::string&),
                   const std::string& input, const std::string& path,
                   const mast_mc_options* options, mast_mc_result* result, char* errbuf,
                   std::size_t errbuf_size) {
  if (result != nullptr) *result = mast_mc_result{};
  mast_mc_options opt;
  std::string err;
  if (options == nullptr) {
    write_errbuf(errbuf, errbuf_size, "mast_mc_run: options is NULL");
    return MAST_INVALID_ARGUMENT;
  }
  // 56 bytes: the 0.2.0 struct, before flags
  if (!read_options(options, offsetof(mast_mc_options, flags), opt, err, "mast_mc_options")) {
    write_errbuf(errbuf, errbuf_size, err);
    return MAST_INVALID_ARGUMENT;
  }
  if (opt.runs < 1 || opt.workers < 0 || opt.out_dir == nullptr || opt.out_dir[0] == '\0' ||
      (opt.resume != 0 && opt.resume != 1) || (opt.force != 0 && opt.force != 1) ||
      (opt.resume == 1 && opt.force == 1) || (opt.flags & ~MAST_MC_THREADS) != 0) {
    write_errbuf(errbuf, errbuf_size,
                 "mast_mc_run: needs runs >= 1, workers >= 0, a non-empty out_dir, resume 0 or 1, "
                 "force 0 or 1 (not both 1), flags of MAST_MC_THREADS only");
    return MAST_INVALID_ARGUMENT;
  }
  mast::LoadResult r = load(input, opt.base_dir != nullptr ? opt.base_dir : "");
  const std::string text = path.empty() ? input : r.text;
  if (!r.ok()) {
    write_errbuf(errbuf, errbuf_size, load_errors_text(r));
    return MAST_INVALID_SCENARIO;
  }
  mast::CampaignOptions c;
  c.scenario_path = path.empty() ? std::string()
                                 : std::filesystem::absolute(path).lexically_normal().string();
  c.scenario_digest = mast::inputs_digest(text, r.referenced_files);
  c.seed = opt.seed;
  c.run_begin = 0;
  c.run_end = opt.runs;
  const unsigned cores = std::thread::hardware_concurrency();
  c.threads = opt.workers > 0 ? opt.workers : static_cast<int>(cores > 0 ? cores : 1);
  c.out_dir = opt.out_dir;
  c.resume = opt.resume == 1;
  c.worker_threads = (opt.flags & MAST_MC_THREADS) != 0;
  // one caller per campaign directory, and a new campaign never mixes with an old one's files
  // (resume is the legitimate reuse; force replaces them), as `mast mc`
  mast::DirLock lock;
  try {
    lock = mast::DirLock::acquire(c.out_dir);
  } catch (const std::exception& e) {
    write_errbuf(errbuf, errbuf_size, std::string("mast_mc_run: ") + e.what());
    return MAST_IO_ERROR;
  }
  if (!c.resume) {
    const std::string why = prepare_campaign_dir(c.out_dir, opt.force == 1);
    if (!why.empty()) {
      write_errbuf(errbuf, errbuf_size, "mast_mc_run: " + why);
      return MAST_IO_ERROR;
    }
  }
  c.caller_holds_lock = true;
  if (opt.progress != nullptr) {
    const mast_mc_progress_fn fn = opt.progress;
    void* user = opt.user;
    c.keep_going = [fn, user](const mast::CampaignProgress& p) {
      return fn(user, p.done, p.total, p.collisions) == 0;
    };
  }
  mast::CampaignProgress p;
  try {
    p = mast::run_campaign(r.scenario, c);
  } catch (const std::runtime_error& e) {
    write_errbuf(errbuf, errbuf_size, std::string("mast_mc_run: ") + e.what());
    return MAST_IO_ERROR;
  }
  if (result != nullptr) {
    result->runs_done = p.done;
    result->runs_total = p.total;
    result->collisions = p.collisions;
    result->failures = p.failures;
  }
  if (p.cancelled) {
    write_errbuf(errbuf, errbuf_size,
                 "mast_mc_run: cancelled by the progress callback after " + std::to_string(p.done) +
                     " of " + std::to_string(p.total) + " runs");
    return MAST_CANCELLED;
  }
  write_errbuf(errbuf, errbuf_size, "");
  return MAST_OK;
}

}  // namespace

extern "C" {

MAST_API mast_status mast_mc_run_file(const char* path, const struct mast_mc_options* options,
                                      struct mast_mc_result* result, char* errbuf,
                                      size_t errbuf_size) {
  return errbuf_guarded(errbuf, errbuf_size, [&]() -> mast_status {
    if (path == nullptr) {
      write_errbuf(errbuf, errbuf_size, "mast_mc_run_file: path is NULL");
      return MAST_INVALID_ARGUMENT;
    }
    return mc_run(load_file, path, path, options, result, errbuf, errbuf_size);
  });
}

MAST_API mast_status mast_mc_run_json(const char* json_text, const struct mast_mc_options* options,
                                      struct mast_mc_result* result, char* errbuf,
                                      size_t errbuf_size) {
  return errbuf_guarded(errbuf, errbuf_size, [&]() -> mast_status {
    if (json_text == nullptr) {
      write_errbuf(errbuf, errbuf_size, "mast_mc_run_json: json_text is NULL");
      return MAST_INVALID_ARGUMENT;
    }
    return mc_run(load_text, json_text, "", options, result, errbuf, errbuf_size);
  });
}

}  // extern "C"
