// One description per scene parameter (issue 13): its scene key, type, units, allowed
// range, meaning and the name of its attribute in /parameters/<method>, together with the
// member of the method's Parameters struct it fills. The YAML reading
// (engine::read_parameters, scene_keys.hpp), the HDF5 attributes
// (engine::write_parameter_attributes, state_file.hpp) and the README tables
// (markdown_table below; tests/channel/test_parameter_tables.cpp checks that each README
// shows exactly this text) all come from the table, so a parameter is described once.
//
// The tables: engine::channel_parameters<P>() (the keys PD and SPH share, in
// channel_parameters.hpp), pd::parameter_table() (src/methods/pd/parameter_table.cpp),
// sph::parameter_table() (src/methods/sph/parameter_table.cpp). Adding a parameter is one entry
// there (and the member in the struct); then regenerate the README table
// (SUSPENSION_UPDATE_README=1 build/bin/parameter_table_tests).
//
// This header needs neither YAML nor HDF5 (the physics never sees either): it includes core
// only, so it is installed with the package's component `common` (C++17), for a consumer that
// describes its own scene keys the same way: frac1d (frac1d/src/scene_parameters.cpp).
// tests/common/source_rules.sh files it in the layer core, which keeps it on core.
#pragma once

#include <suspension/core/range.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace suspension::engine {

enum class ParameterType {
  number,      // a double in `range`
  integer,     // an integer in `range` (integer bounds); HDF5: an integer attribute
  flag,        // YAML true / false; HDF5: 1 / 0
  choice,      // one of `choices` (the value is the index of the name); HDF5: the name
  named_flag,  // one of two `choices`, the first meaning true; HDF5: 1 / 0
  text,        // a string or path (with `choices` or `choices_of`: one of them); HDF5: a string
  structured,  // a list or map the scene's own code reads (and writes); described here for the
               // README only (get/set empty; default_text, allowed_text say what it takes)
};

template <class P>
struct Parameter {
  std::string_view key;         // scene key; "group.key" for a key of a sub-map
  ParameterType type = ParameterType::number;
  double (*get)(const P&) = nullptr;  // the value (choice: the index of its name)
  void (*set)(P&, double) = nullptr;
  std::string_view units;       // units of the value; HDF5 "<attribute>_units" of a number
  yaml::Range range;            // number, integer: the allowed values
  std::vector<std::string_view> choices;  // choice, named_flag
  std::string_view attribute;   // attribute in /parameters/<method>; empty: not written
  std::string_view meaning;
  // Optional. A range that depends on keys read before (the README shows allowed_text);
  // README texts where the default or the range is not the plain value.
  yaml::Range (*range_of)(const P&) = nullptr;
  std::string_view default_text;
  std::string_view allowed_text;
  bool written_as_number = false;  // an integer key kept as a number attribute (with units)
  // integer: the exact value and bounds (64-bit seeds and step counts do not pass through a
  // double); text: the value; choices known only at run time (the registered methods).
  std::int64_t (*get_integer)(const P&) = nullptr;
  void (*set_integer)(P&, std::int64_t) = nullptr;
  std::int64_t low = 0, high = 0;
  std::string (*get_text)(const P&) = nullptr;
  void (*set_text)(P&, const std::string&) = nullptr;
  std::vector<std::string> (*choices_of)() = nullptr;
  bool required = false;  // no default: a scene must give the key (integer)

  // The entry with one optional field set (for the tables: `integer(...).with_allowed_text("...")`).
  Parameter with_allowed_text(std::string_view text) const { auto e = *this; e.allowed_text = text; return e; }
  Parameter with_default_text(std::string_view text) const { auto e = *this; e.default_text = text; return e; }
  Parameter with_range_of(yaml::Range (*f)(const P&)) const { auto e = *this; e.range_of = f; return e; }
  Parameter with_value(double (*g)(const P&)) const { auto e = *this; e.get = g; return e; }
  Parameter with_units(std::string_view units_text) const { auto e = *this; e.units = units_text; return e; }
  Parameter with_choices_of(std::vector<std::string> (*f)()) const { auto e = *this; e.choices_of = f; return e; }
  Parameter as_required() const { auto e = *this; e.required = true; return e; }
  Parameter as_number_attribute(std::string_view units_text) const {
    auto e = *this;
    e.written_as_number = true;
    e.units = units_text;
    return e;
  }
};

// get / set of a member of P (double, integer, bool, or an enum whose values are the
// indices of its names), for the table entries.
template <auto Member, class P>
double member_value(const P& p) {
  using T = std::remove_cv_t<std::remove_reference_t<decltype(p.*Member)>>;
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<std::underlying_type_t<T>>(p.*Member));
  } else {
    return static_cast<double>(p.*Member);
  }
}
template <auto Member, class P>
void set_member(P& p, double v) {
  using T = std::remove_cv_t<std::remove_reference_t<decltype(p.*Member)>>;
  if constexpr (std::is_same_v<T, bool>) {
    p.*Member = v != 0.0;
  } else if constexpr (std::is_enum_v<T>) {
    p.*Member = static_cast<T>(static_cast<std::underlying_type_t<T>>(v));
  } else {
    p.*Member = static_cast<T>(v);
  }
}

template <auto Member, class P>
std::int64_t member_integer(const P& p) {
  return static_cast<std::int64_t>(p.*Member);
}
template <auto Member, class P>
void set_member_integer(P& p, std::int64_t v) {
  p.*Member = static_cast<std::remove_cv_t<std::remove_reference_t<decltype(p.*Member)>>>(v);
}
// A std::string or std::filesystem::path member.
template <auto Member, class P>
std::string member_text(const P& p) {
  if constexpr (std::is_same_v<std::remove_cv_t<std::remove_reference_t<decltype(p.*Member)>>, std::string>) {
    return p.*Member;
  } else {
    return (p.*Member).string();
  }
}
template <auto Member, class P>
void set_member_text(P& p, const std::string& v) {
  p.*Member = v;
}

// An entry without its access to P (text, structured and member_entry add it).
template <class P>
Parameter<P> described(std::string_view key, ParameterType type, std::string_view attribute,
                       std::string_view meaning) {
  Parameter<P> e;
  e.key = key;
  e.type = type;
  e.attribute = attribute;
  e.meaning = meaning;
  return e;
}

// An entry for a (number, integer, bool or enum) member of P; the helpers below name its type.
template <class P, auto Member>
Parameter<P> member_entry(std::string_view key, ParameterType type, std::string_view attribute,
                          std::string_view meaning) {
  auto e = described<P>(key, type, attribute, meaning);
  e.get = &member_value<Member, P>;
  e.set = &set_member<Member, P>;
  return e;
}

template <class P, auto Member>
Parameter<P> number(std::string_view key, std::string_view attribute, std::string_view units,
                    const yaml::Range& range, std::string_view meaning) {
  auto e = member_entry<P, Member>(key, ParameterType::number, attribute, meaning);
  e.units = units;
  e.range = range;
  return e;
}
template <class P, auto Member>
Parameter<P> integer(std::string_view key, std::string_view attribute, std::int64_t low, std::int64_t high,
                     std::string_view meaning) {
  auto e = member_entry<P, Member>(key, ParameterType::integer, attribute, meaning);
  e.range = yaml::closed(static_cast<double>(low), static_cast<double>(high));
  e.get_integer = &member_integer<Member, P>;
  e.set_integer = &set_member_integer<Member, P>;
  e.low = low;
  e.high = high;
  return e;
}
template <class P, auto Member>
Parameter<P> flag(std::string_view key, std::string_view attribute, std::string_view meaning) {
  return member_entry<P, Member>(key, ParameterType::flag, attribute, meaning);
}
// A bool member chosen by name: `on` means true, `off` false.
template <class P, auto Member>
Parameter<P> named_flag(std::string_view key, std::string_view attribute, std::string_view on, std::string_view off,
                        std::string_view meaning) {
  auto e = member_entry<P, Member>(key, ParameterType::named_flag, attribute, meaning);
  e.choices = {on, off};
  return e;
}
// An enum (or bool: false, true) member chosen by name; `names` in the order of its values.
template <class P, auto Member>
Parameter<P> choice(std::string_view key, std::string_view attribute, std::vector<std::string_view> names,
                    std::string_view meaning) {
  auto e = member_entry<P, Member>(key, ParameterType::choice, attribute, meaning);
  e.choices = std::move(names);
  return e;
}

// A string or path member; with `names`, one of them.
template <class P, auto Member>
Parameter<P> text(std::string_view key, std::string_view attribute, std::vector<std::string_view> names,
                  std::string_view meaning) {
  auto e = described<P>(key, ParameterType::text, attribute, meaning);
  e.get_text = &member_text<Member, P>;
  e.set_text = &set_member_text<Member, P>;
  e.choices = std::move(names);
  return e;
}
// A list or map read by the scene's own code (the README row only).
template <class P>
Parameter<P> structured(std::string_view key, std::string_view default_text, std::string_view allowed_text,
                        std::string_view attribute, std::string_view meaning) {
  auto e = described<P>(key, ParameterType::structured, attribute, meaning);
  e.default_text = default_text;
  e.allowed_text = allowed_text;
  return e;
}

// The allowed names of a text entry (empty: any text).
template <class P>
std::vector<std::string> choice_names(const Parameter<P>& e) {
  if (e.choices_of) return e.choices_of();
  return {e.choices.begin(), e.choices.end()};
}

// The default (the value of P{}) and the allowed values of an entry, as the README shows them.
template <class P>
std::string default_text(const Parameter<P>& e) {
  if (!e.default_text.empty()) return std::string(e.default_text);
  if (e.type == ParameterType::text) {
    const std::string v = e.get_text(P{});
    return v.empty() ? "(none)" : v;
  }
  if (e.type == ParameterType::structured) return "";
  if (e.required) return "required";
  if (e.type == ParameterType::integer) return std::to_string(e.get_integer(P{}));
  const double v = e.get(P{});
  switch (e.type) {
    case ParameterType::number: return yaml::number_text(v);
    case ParameterType::integer: return std::to_string(static_cast<std::int64_t>(v));
    case ParameterType::flag: return v != 0.0 ? "true" : "false";
    case ParameterType::choice: return std::string(e.choices.at(static_cast<std::size_t>(v)));
    case ParameterType::named_flag: return std::string(e.choices.at(v != 0.0 ? 0 : 1));
    case ParameterType::text:
    case ParameterType::structured: break;
  }
  return {};
}

template <class P>
std::string allowed_text(const Parameter<P>& e) {
  if (!e.allowed_text.empty()) return std::string(e.allowed_text);
  switch (e.type) {
    case ParameterType::number: return e.range.text();
    case ParameterType::integer:
      return "integer in [" + std::to_string(e.low) + ", " + std::to_string(e.high) + "]";
    case ParameterType::flag: return "true, false";
    case ParameterType::choice:
    case ParameterType::named_flag:
    case ParameterType::text: {
      if (e.type == ParameterType::text && e.choices.empty()) return "text";
      std::string list;
      for (const auto& c : e.choices) list += (list.empty() ? "" : ", ") + std::string(c);
      return list;
    }
    case ParameterType::structured: break;
  }
  return {};
}

// The units column: a number's units; for flags and named flags how HDF5 writes them.
template <class P>
std::string units_text(const Parameter<P>& e) {
  switch (e.type) {
    case ParameterType::flag:
    case ParameterType::named_flag:
    case ParameterType::choice:
    case ParameterType::text: return "";
    case ParameterType::integer:
    case ParameterType::number:
    case ParameterType::structured: return std::string(e.units);
  }
  return {};
}

// The README table of a method's scene keys (Markdown), one row per entry in table order.
// `attribute_column`: the heading of the last column (where the attributes are written).
template <class P>
std::string markdown_table(const std::vector<Parameter<P>>& table,
                           const std::string& attribute_column = "`/parameters` attribute") {
  std::string out =
      "| key | default | units | allowed | meaning | " + attribute_column + " |\n"
      "|---|---|---|---|---|---|\n";
  for (const auto& e : table) {
    out += "| `" + std::string(e.key) + "` | " + default_text(e) + " | " + units_text(e) + " | " + allowed_text(e) +
           " | " + std::string(e.meaning) + " | " +
           (e.attribute.empty() ? std::string("-") : "`" + std::string(e.attribute) + "`") + " |\n";
  }
  return out;
}

}  // namespace suspension::engine
