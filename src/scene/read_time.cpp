// The time block and the time functions that scale boundary velocities, loads and the base
// acceleration.
#include <climits>
#include <filesystem>
#include <string>

#include "scene/accelerogram.hpp"
#include "scene/block_readers.hpp"

namespace otm::scene_reader {

TimeFunction parse_time_function(const json& j, const Loc& loc) {
  using T = TimeFunction::Type;
  static const EnumTable<T> kTypes = {{"constant", T::constant},
                                      {"ramp", T::ramp},
                                      {"half_cosine", T::half_cosine},
                                      {"harmonic", T::harmonic},
                                      {"record", T::record}};
  TimeFunction f;
  f.type = peek_enum(j, loc, "type", kTypes);
  const std::string variant = "for type " + j.at("type").dump();
  switch (f.type) {
    case T::constant: {
      Obj o(j, loc, {"type"}, variant);
      o.get("type");
      o.finish();
      break;
    }
    case T::ramp:
    case T::half_cosine: {
      Obj o(j, loc, {"type", "duration"}, variant);
      o.get("type");
      f.duration = o.positive("duration");
      o.finish();
      break;
    }
    case T::harmonic: {
      Obj o(j, loc, {"type", "frequency", "phase", "ramp_periods"}, variant);
      o.get("type");
      f.frequency = o.positive("frequency");
      f.phase = o.number_or("phase", 0.0);
      f.ramp_periods = o.number_or("ramp_periods", 0.0);
      if (f.ramp_periods < 0.0)
        o.at("ramp_periods")
            .fail(fmt(f.ramp_periods) + " is out of range; allowed ramp_periods >= 0");
      o.finish();
      break;
    }
    case T::record: {
      // A recorded history (accelerogram), read now; path relative to the scene file.
      static const EnumTable<RecordFormat> kFormats = {{"two_column", RecordFormat::two_column},
                                                       {"peer_at2", RecordFormat::peer_at2}};
      Obj o(j, loc, {"type", "file", "format"}, variant);
      o.get("type");
      const std::string file = o.str("file");
      if (file.empty()) o.at("file").fail("\"\" is empty; allowed a path to a record file");
      const RecordFormat format = o.enumeration_or("format", kFormats, record_format_of(file));
      std::filesystem::path resolved(file);
      if (resolved.is_relative())
        resolved = std::filesystem::path(loc.file()).parent_path() / resolved;
      o.finish();
      f = read_record(resolved.lexically_normal().string(), loc.file(), o.at("file").path(),
                      format);
      break;
    }
  }
  return f;
}

TimeFunction optional_time_function(Obj& o) {
  const json* v = o.find("time_function");
  return v ? parse_time_function(*v, o.at("time_function")) : TimeFunction{};
}

TimeSpec parse_time(const json& j, const Loc& loc) {
  Obj o(j, loc, {"end", "cfl", "dt", "max_steps", "critical_dt_every"});
  TimeSpec t;
  t.end = o.positive("end");
  t.cfl = o.number_or("cfl", t.cfl);
  if (!(t.cfl > 0.0 && t.cfl <= 2.0))
    o.at("cfl").fail(fmt(t.cfl) + " is out of range; allowed 0 < cfl <= 2");
  t.dt = o.optional_number("dt");
  if (t.dt) check_positive(*t.dt, o.at("dt"));
  if (t.dt && !(t.end / *t.dt <= kMaxSteps))
    o.at("dt").fail(fmt(*t.dt) + " gives " + fmt6(t.end / *t.dt) +
                    " steps to time.end = " + fmt(t.end) + " s; allowed dt >= time.end / " +
                    fmt6(kMaxSteps) + " (at most " + fmt6(kMaxSteps) + " steps)");
  if (t.dt && !(*t.dt <= t.end))
    o.at("dt").fail(fmt(*t.dt) + " is longer than time.end = " + fmt(t.end) +
                    " s; allowed dt <= time.end");
  t.max_steps = o.optional_integer("max_steps", 1);
  if (const auto every = o.optional_integer("critical_dt_every", 1)) {
    if (*every > INT_MAX) o.at("critical_dt_every").fail(std::to_string(*every) + " is too large");
    t.critical_dt_every = static_cast<int>(*every);
  }
  o.finish();
  return t;
}

}  // namespace otm::scene_reader
