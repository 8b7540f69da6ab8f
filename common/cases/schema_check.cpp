// The generic walk over the case schema: a YAML tree is checked key by key against schema.cpp's
// declarations and normalised (defaults filled, numbers in canonical text); the emitter of the
// normalised tree; small text helpers shared by the loader.
#include "common/cases/schema.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace psm::cases::schema {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

} // namespace

std::string as_written(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "";
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << node;
  return e.c_str();
}

std::string format_double(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  std::string text(buffer, result.ptr);
  // "1e-09" -> "1.0e-09": with a dot, YAML 1.1 readers (PyYAML) see a float too.
  const auto e = text.find('e');
  if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
  return text;
}

std::optional<double> parse_double(std::string_view text) {
  static const std::vector<std::string> infinities = {".inf", ".Inf", ".INF"};
  static const std::vector<std::string> nans = {".nan", ".NaN", ".NAN"};
  bool negative = false;
  std::string_view body = text;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) {
    negative = body[0] == '-';
    body.remove_prefix(1);
  }
  for (const auto& s : infinities)
    if (body == s) return negative ? -HUGE_VAL : HUGE_VAL;
  for (const auto& s : nans)
    if (text == s) return std::numeric_limits<double>::quiet_NaN();
  if (body.empty() || body[0] == '+' || body[0] == '-') return std::nullopt;
  double v = 0.0;
  const auto result = std::from_chars(body.data(), body.data() + body.size(), v);
  if (result.ec == std::errc::result_out_of_range) return negative ? -HUGE_VAL : HUGE_VAL;
  if (result.ec != std::errc{} || result.ptr != body.data() + body.size()) return std::nullopt;
  return negative ? -v : v;
}

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

std::string suggestion(std::string_view name, const std::vector<std::string>& candidates) {
  std::size_t best = 3;
  std::string found;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best) {
      best = d;
      found = c;
    }
  }
  return found.empty() ? "" : " did you mean '" + found + "'?";
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(sep, start);
    parts.push_back(text.substr(start, end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

bool is_index(std::string_view s) {
  return !s.empty() && s.size() < 10 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

namespace {

std::string child_path(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "." + name;
}

std::string shape_of(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "nothing";
  return "a scalar";
}

std::string expected_of(const Key& k) {
  switch (k.type) {
  case Type::real:
    return "a number";
  case Type::integer:
    return "an integer";
  case Type::boolean:
    return "true or false";
  case Type::string:
    return "a string";
  case Type::enumeration:
    return "a name";
  case Type::map:
    return "a map";
  case Type::list:
    return "a list of maps";
  case Type::real_list:
    return "a list of exactly " + std::to_string(k.n_items) + " numbers";
  case Type::point_list:
    return "a list of at least " + std::to_string(k.n_items) + " points [x, y]";
  case Type::sweeps:
    return "a list of maps (key: [values])";
  case Type::expression:
    return "a number or an expression";
  case Type::named_values:
    return "a map of names to values";
  }
  return "";
}

bool in_range(const Key& k, double v) {
  if (k.min && (k.min->open ? !(v > k.min->value) : !(v >= k.min->value))) return false;
  if (k.max && (k.max->open ? !(v < k.max->value) : !(v <= k.max->value))) return false;
  return true;
}

class Walk {
public:
  explicit Walk(const Context& ctx) : ctx_(ctx) {}

  YAML::Node value(const Key& k, const YAML::Node& in, const std::string& path) const {
    switch (k.type) {
    case Type::map:
      return map(k, in, path);
    case Type::list:
      return list(k, in, path);
    case Type::real_list:
      return real_list(k, in, path);
    case Type::point_list:
      return point_list(k, in, path);
    case Type::sweeps:
      return sweeps(in, path);
    case Type::named_values:
      return named_values(k, in, path);
    default:
      return scalar(k, in, path);
    }
  }

private:
  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& problem) const {
    throw CaseError(ctx_.file, key, value, problem);
  }

  void need_kind(const Key& k, const YAML::Node& in, const std::string& path, bool ok) const {
    if (ok) return;
    if (in.IsNull()) fail(path, "", "has no value: expected " + expected_of(k));
    fail(path, as_written(in), "wrong type: expected " + expected_of(k) + ", got " + shape_of(in));
  }

  YAML::Node scalar(const Key& k, const YAML::Node& in, const std::string& path) const {
    need_kind(k, in, path, in.IsScalar());
    const std::string& text = in.Scalar();
    switch (k.type) {
    case Type::real: {
      const auto v = parse_double(text);
      if (!v) fail(path, text, "not a number: expected a number");
      if (!std::isfinite(*v)) fail(path, text, "not a finite number: expected a finite number");
      check_range(k, *v, text, path);
      return YAML::Node(format_double(*v));
    }
    case Type::integer:
      return YAML::Node(std::to_string(integer(k, text, path)));
    case Type::boolean:
      if (text == "true" || text == "True" || text == "TRUE") return YAML::Node("true");
      if (text == "false" || text == "False" || text == "FALSE") return YAML::Node("false");
      fail(path, text, "not a boolean: expected true or false");
    case Type::expression: {
      // A number is checked as a number; anything else is an expression, compiled once the
      // constants are known (case_expressions.cpp).
      if (const auto v = parse_double(text)) {
        if (!std::isfinite(*v)) fail(path, text, "not a finite number: expected a finite number");
        check_range(k, *v, text, path);
        return YAML::Node(format_double(*v));
      }
      if (text.find_first_not_of(" \t") == std::string::npos)
        fail(path, text, "empty: expected a number or an expression");
      return YAML::Node(text);
    }
    case Type::enumeration: {
      const auto names = valid_names(k, ctx_.registries);
      if (!names.empty() && std::find(names.begin(), names.end(), text) == names.end())
        fail(path, text,
             "unknown name; valid names: " + join(names) + "." + suggestion(text, names));
      return YAML::Node(text);
    }
    default:
      if (k.non_empty && text.empty()) fail(path, text, "must not be empty");
      return YAML::Node(text);
    }
  }

  long long integer(const Key& k, const std::string& text, const std::string& path) const {
    long long n = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), n);
    if (result.ec != std::errc{} || result.ptr != text.data() + text.size()) {
      const auto v = parse_double(text);
      if (!v) fail(path, text, "not a number: expected an integer");
      if (!std::isfinite(*v)) fail(path, text, "not a finite number: expected an integer");
      if (std::fabs(*v) > 9.007199254740992e15)
        fail(path, text, "out of range: must be " + range_text(k));
      if (*v != std::floor(*v)) fail(path, text, "not an integer: expected a whole number");
      n = static_cast<long long>(*v);
    }
    check_range(k, static_cast<double>(n), text, path);
    return n;
  }

  void check_range(const Key& k, double v, const std::string& text, const std::string& path) const {
    if (!in_range(k, v)) fail(path, text, "out of range: must be " + range_text(k));
  }

  YAML::Node map(const Key& k, const YAML::Node& in, const std::string& path) const {
    const bool present = in.IsDefined() && !in.IsNull();
    if (present) need_kind(k, in, path, in.IsMap());
    std::vector<std::string> names;
    for (const auto& c : k.children)
      names.push_back(c.name);
    if (present) {
      std::vector<std::string> seen;
      for (const auto& item : in) {
        const std::string name = item.first.IsScalar() ? item.first.Scalar() : "?";
        const std::string p = child_path(path, name);
        if (std::find(seen.begin(), seen.end(), name) != seen.end())
          fail(p, as_written(item.second), "duplicate key");
        seen.push_back(name);
        if (std::find(names.begin(), names.end(), name) == names.end())
          fail(p, as_written(item.second),
               "unknown key;" + suggestion(name, names) + " valid keys in " +
                   (path.empty() ? std::string("the top level") : path) + ": " + join(names));
      }
    }
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& c : k.children) {
      const YAML::Node child = present ? in[c.name] : YAML::Node();
      const bool given = present && child.IsDefined();
      const std::string p = child_path(path, c.name);
      bool condition = false;
      std::string reason;
      if (!c.when_key.empty()) {
        const YAML::Node sibling_node = static_cast<const YAML::Node&>(out)[c.when_key];
        const std::string sibling = sibling_node.IsDefined() ? sibling_node.Scalar() : "";
        condition =
            std::find(c.when_values.begin(), c.when_values.end(), sibling) != c.when_values.end();
        reason = child_path(path, c.when_key) + " = " + join(c.when_values, " or ");
      }
      if (given) {
        if (c.only_when && !condition) fail(p, as_written(child), "only allowed when " + reason);
        out[c.name] = value(c, child, p);
      } else if (c.only_when && !condition) {
        continue; // not allowed here: no default either
      } else if (c.required || (condition && c.when_required)) {
        fail(p, "",
             "missing required key" + (condition ? " (required when " + reason + ")" : "") + ": " +
                 c.help);
      } else if (c.type == Type::map) {
        out[c.name] = map(c, YAML::Node(), p);
      } else if (c.type == Type::list || c.type == Type::sweeps) {
        out[c.name] = YAML::Node(YAML::NodeType::Sequence);
      } else if (c.default_value) {
        out[c.name] = *c.default_value;
      }
    }
    return out;
  }

  YAML::Node list(const Key& k, const YAML::Node& in, const std::string& path) const {
    need_kind(k, in, path, in.IsSequence());
    if (in.size() < k.n_items)
      fail(path, as_written(in), "needs at least " + std::to_string(k.n_items) + " item(s)");
    YAML::Node out(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < in.size(); ++i) {
      const std::string p = child_path(path, std::to_string(i));
      const YAML::Node item = in[i];
      if (!item.IsMap()) need_kind(make_key("", Type::map, ""), item, p, false);
      out.push_back(map(k, item, p));
    }
    return out;
  }

  YAML::Node real_list(const Key& k, const YAML::Node& in, const std::string& path) const {
    need_kind(k, in, path, in.IsSequence());
    if (in.size() != k.n_items)
      fail(path, as_written(in),
           "wrong length: expected " + expected_of(k) + ", got " + std::to_string(in.size()));
    YAML::Node out(YAML::NodeType::Sequence);
    out.SetStyle(YAML::EmitterStyle::Flow);
    for (std::size_t i = 0; i < in.size(); ++i)
      out.push_back(scalar(k.children[0], in[i], child_path(path, std::to_string(i))));
    return out;
  }

  YAML::Node point_list(const Key& k, const YAML::Node& in, const std::string& path) const {
    need_kind(k, in, path, in.IsSequence());
    if (in.size() < k.n_items)
      fail(path, as_written(in),
           "too short: expected " + expected_of(k) + ", got " + std::to_string(in.size()));
    YAML::Node out(YAML::NodeType::Sequence);
    out.SetStyle(YAML::EmitterStyle::Flow);
    for (std::size_t i = 0; i < in.size(); ++i)
      out.push_back(real_list(k.children[0], in[i], child_path(path, std::to_string(i))));
    return out;
  }

  /// A map of free names: each an identifier, its value checked against children[0].
  YAML::Node named_values(const Key& k, const YAML::Node& in, const std::string& path) const {
    YAML::Node out(YAML::NodeType::Map);
    if (!in.IsDefined() || in.IsNull()) return out;
    need_kind(k, in, path, in.IsMap());
    std::vector<std::string> seen;
    for (const auto& item : in) {
      const std::string name = item.first.IsScalar() ? item.first.Scalar() : "?";
      const std::string p = child_path(path, name);
      if (std::find(seen.begin(), seen.end(), name) != seen.end())
        fail(p, as_written(item.second), "duplicate key");
      seen.push_back(name);
      out[name] = value(k.children[0], item.second, p);
    }
    return out;
  }

  YAML::Node sweeps(const YAML::Node& in, const std::string& path) const {
    const Key k = make_key("", Type::sweeps, "");
    need_kind(k, in, path, in.IsSequence());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const std::string p = child_path(path, std::to_string(i));
      const YAML::Node sweep = in[i];
      if (!sweep.IsMap() || sweep.size() == 0)
        fail(p, as_written(sweep), "expected a map of at least one axis: key: [values]");
      std::vector<std::string> seen;
      for (const auto& axis : sweep) {
        const std::string name = axis.first.IsScalar() ? axis.first.Scalar() : "?";
        const std::string q = child_path(p, name);
        if (std::find(seen.begin(), seen.end(), name) != seen.end())
          fail(q, as_written(axis.second), "duplicate axis");
        seen.push_back(name);
        std::string problem;
        const auto parts = split(name, '.');
        if (parts.front() == "sweeps") fail(q, as_written(axis.second), "cannot sweep the sweeps");
        if (!resolve(parts, problem)) fail(q, as_written(axis.second), problem);
        if (!axis.second.IsSequence() || axis.second.size() == 0)
          fail(q, as_written(axis.second), "expected a non-empty list of values");
      }
    }
    return YAML::Clone(in);
  }

  const Context& ctx_;
};

void emit_value(YAML::Emitter& e, const Key& k, const YAML::Node& n);

void emit_map(YAML::Emitter& e, const Key& k, const YAML::Node& n) {
  e << YAML::BeginMap;
  for (const auto& c : k.children) {
    const YAML::Node child = n[c.name];
    if (!child.IsDefined()) continue;
    e << YAML::Key << c.name << YAML::Value;
    emit_value(e, c, child);
  }
  e << YAML::EndMap;
}

void emit_value(YAML::Emitter& e, const Key& k, const YAML::Node& n) {
  switch (k.type) {
  case Type::map:
    emit_map(e, k, n);
    return;
  case Type::list:
    e << (n.size() == 0 ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& item : n)
      emit_map(e, k, item);
    e << YAML::EndSeq;
    return;
  case Type::real_list:
    e << YAML::Flow << YAML::BeginSeq;
    for (const auto& item : n)
      emit_value(e, k.children[0], item);
    e << YAML::EndSeq;
    return;
  case Type::named_values:
    e << (n.size() == 0 ? YAML::Flow : YAML::Block) << YAML::BeginMap;
    for (const auto& item : n) {
      e << YAML::Key << item.first.Scalar() << YAML::Value;
      emit_value(e, k.children[0], item.second);
    }
    e << YAML::EndMap;
    return;
  case Type::expression: // a number plain, an expression quoted (it may hold ',' or ':')
    if (parse_double(n.Scalar()))
      e << n.Scalar();
    else
      e << YAML::DoubleQuoted << n.Scalar();
    return;
  case Type::point_list:
    e << YAML::Flow << YAML::BeginSeq;
    for (const auto& point : n) {
      e << YAML::Flow << YAML::BeginSeq;
      for (const auto& item : point)
        e << item.Scalar();
      e << YAML::EndSeq;
    }
    e << YAML::EndSeq;
    return;
  case Type::sweeps:
    e << (n.size() == 0 ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& sweep : n) {
      e << YAML::BeginMap;
      for (const auto& axis : sweep) {
        e << YAML::Key << axis.first.Scalar() << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const auto& value : axis.second)
          e << value;
        e << YAML::EndSeq;
      }
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
    return;
  case Type::string:
    e << YAML::DoubleQuoted << n.Scalar();
    return;
  default:
    e << n.Scalar();
  }
}

} // namespace

YAML::Node validate(const YAML::Node& in, const Context& ctx) {
  return Walk(ctx).value(root(), in, "");
}

std::string emit(const YAML::Node& normalised) {
  YAML::Emitter e;
  emit_map(e, root(), normalised);
  return std::string(e.c_str()) + "\n";
}

} // namespace psm::cases::schema
