// Shape spec parsing: `NAME:key=value,key=value` with documented keys and defaults.
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/number_text.hpp>
#include <spacewalk/shapes/params.hpp>

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

namespace sw::shapes {
namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

bool parse_finite(const std::string& s, double& out) {
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);  // "+0.5" reads as 0.5
  return sw::parse_double(v, out) && std::isfinite(out);
}

// Largest single resolution axis: keeps products well inside double/int range before the
// simplex budget is checked.
constexpr long long kMaxAxis = 100'000'000;

}  // namespace

std::pair<std::string, std::string> split_spec(const std::string& spec) {
  const size_t colon = spec.find(':');
  if (colon == std::string::npos) return {trim(spec), ""};
  return {trim(spec.substr(0, colon)), spec.substr(colon + 1)};
}

Params::Params(const ShapeInfo& info, const std::string& args) : info_(info) {
  size_t pos = 0;
  const std::string a = trim(args);
  if (a.empty()) return;
  while (pos <= a.size()) {
    size_t comma = a.find(',', pos);
    if (comma == std::string::npos) comma = a.size();
    const std::string item = trim(a.substr(pos, comma - pos));
    pos = comma + 1;
    if (item.empty()) fail("empty parameter in '" + args + "' (write key=value,key=value)");
    const size_t eq = item.find('=');
    if (eq == std::string::npos) fail("parameter '" + item + "' is not of the form key=value");
    const std::string key = trim(item.substr(0, eq)), value = trim(item.substr(eq + 1));
    if (!param(key)) {
      std::string known;
      for (const auto& p : info_.params) {
        if (!known.empty()) known += ", ";
        known += p.name;
      }
      fail(fmt::format("unknown parameter '{}' (known: {})", key, known));
    }
    if (value.empty()) fail(fmt::format("parameter '{}' has no value", key));
    if (!given_.emplace(key, value).second) fail(fmt::format("parameter '{}' given twice", key));
  }
}

const ParamInfo* Params::param(const std::string& key) const {
  for (const auto& p : info_.params)
    if (p.name == key) return &p;
  return nullptr;
}

std::string Params::text(const std::string& key) const {
  auto it = given_.find(key);
  if (it != given_.end()) return it->second;
  const ParamInfo* p = param(key);
  if (!p) throw std::logic_error("shape '" + info_.name + "' reads undocumented key " + key);
  return p->default_value;
}

void Params::fail(const std::string& msg) const {
  throw ArgumentError(fmt::format("shape '{}': {}", info_.name, msg));
}

void Params::require(bool ok, const std::string& key, const std::string& why) const {
  if (!ok) fail(fmt::format("parameter {}={}: {}", key, text(key), why));
}

double Params::num(const std::string& key) const {
  double v = 0;
  if (!parse_finite(text(key), v))
    fail(fmt::format("parameter {}={}: not a finite number", key, text(key)));
  return v;
}

long long Params::integer(const std::string& key, long long lo, long long hi) const {
  const std::string t = text(key);
  long long v = 0;
  const char* first = t.data();
  if (!t.empty() && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size() || t.empty())
    fail(fmt::format("parameter {}={}: not an integer", key, t));
  if (v < lo || v > hi) fail(fmt::format("parameter {}={}: out of range [{}, {}]", key, t, lo, hi));
  return v;
}

std::vector<int> Params::res(int dims, const std::vector<int>& min_each,
                             const std::vector<int>& defaults) const {
  auto parse_list = [&](const std::string& t, std::vector<long long>& out) {
    out.clear();
    size_t pos = 0;
    while (pos <= t.size()) {
      size_t x = t.find_first_of("xX", pos);
      if (x == std::string::npos) x = t.size();
      const std::string tok = t.substr(pos, x - pos);
      long long v = 0;
      auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
      if (tok.empty() || ec != std::errc() || ptr != tok.data() + tok.size())
        fail(fmt::format("parameter res={}: '{}' is not a positive integer", t, tok));
      if (v < 1 || v > kMaxAxis)
        fail(fmt::format("parameter res={}: {} out of range [1, {}]", t, v, kMaxAxis));
      out.push_back(v);
      pos = x + 1;
    }
  };
  std::vector<long long> def;
  if (!defaults.empty()) {
    def.assign(defaults.begin(), defaults.end());
  } else {
    const ParamInfo* p = param("res");
    parse_list(p ? p->default_value : std::string("1"), def);
  }
  if (int(def.size()) != dims)
    throw std::logic_error("shape '" + info_.name + "': res default has wrong arity");
  std::vector<long long> v;
  if (given("res")) {
    parse_list(text("res"), v);
    if (v.size() == 1 && dims > 1) {
      const long long first = v[0];
      v.assign(dims, 0);
      v[0] = first;
      for (int i = 1; i < dims; ++i)
        v[i] = std::max<long long>(min_each[i], std::llround(double(first) * def[i] / def[0]));
    } else if (int(v.size()) != dims) {
      std::string example = fmt::format("res={}", def[0]);
      for (int i = 1; i < dims; ++i) example += fmt::format("x{}", def[i]);
      fail(fmt::format("parameter res={}: needs {} number{} ({})", text("res"), dims,
                       dims > 1 ? "s" : "", example));
    }
  } else {
    v = def;
  }
  std::vector<int> out(dims);
  for (int i = 0; i < dims; ++i) {
    if (v[i] < min_each[i])
      fail(fmt::format("parameter res={}: axis {} is {}, at least {} needed", text("res"), i + 1,
                       v[i], min_each[i]));
    if (v[i] > kMaxAxis)
      fail(fmt::format("parameter res={}: axis {} too large", text("res"), i + 1));
    out[i] = int(v[i]);
  }
  return out;
}

void Params::check_budget(double simplices) const {
  if (!(simplices <= kMaxSimplices))
    fail(fmt::format("res={} would generate {:.3g} simplices (limit {:.0e})", text("res"),
                     simplices, kMaxSimplices));
}

}  // namespace sw::shapes
