// Scene parsing: toml++ document → SceneSpec, driven by the specs' Visit field lists.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>
#include <toml++/toml.h>

#include "engine/scene/family.h"
#include "engine/scene/format.h"
#include "engine/scene/scene.h"

namespace aeroform {
namespace {

constexpr std::string_view kOverridePrefix = "--set ";

// What the user gave, in words for messages.
std::string TypeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

// "> 0", "in [0, 90]": the valid range as it reads after "must be".
std::string RangeWords(const FieldMeta& meta) {
  const std::string valid = DescribeValid(meta);
  return valid[0] == '[' || valid[0] == '(' ? "in " + valid : valid;
}

SourcePos PosOf(const toml::source_region& r) {
  SourcePos p;
  p.file = r.path ? *r.path : std::string();
  if (p.file.rfind(kOverridePrefix, 0) != 0) {  // an override has no useful line:col
    p.line = static_cast<int>(r.begin.line);
    p.column = static_cast<int>(r.begin.column);
  }
  return p;
}

// State shared by all readers of one document.
struct Context {
  std::string file;
  Diagnostics diagnostics;
  std::map<std::string, SourcePos> sources;

  void Error(const SourcePos& at, const std::string& key, std::string message) {
    diagnostics.push_back({at.file.empty() ? file : at.file, at.line, at.column, key,
                           std::move(message)});
  }
};

// Reads one table into one spec struct; nested tables get their own reader.
class Reader {
 public:
  Reader(const toml::table& table, std::string prefix, Context& ctx)
      : table_(table), prefix_(std::move(prefix)), ctx_(ctx) {}

  template <class T>
  void Field(std::string_view key, T& value, const FieldMeta& meta) {
    known_.push_back(key);
    const toml::node* node = table_.get(key);
    if (node == nullptr) return;
    const std::string path = PathOf(key);
    ctx_.sources[path] = PosOf(node->source());
    Read(*node, path, meta, value);
  }

  template <class S>
  void Section(std::string_view key, S& sub) {
    known_.push_back(key);
    const toml::node* node = table_.get(key);
    if (node == nullptr) return;
    const std::string path = PathOf(key);
    ctx_.sources[path] = PosOf(node->source());
    if (!node->is_table()) {
      Error(*node, path, "expected a table, got " + TypeName(*node));
      return;
    }
    Reader reader(*node->as_table(), path, ctx_);
    sub.Visit(reader);
    reader.CheckUnknown();
  }

  // Every key of the table that no field or section claimed is an error, with a hint.
  void CheckUnknown() const {
    for (auto&& [key, node] : table_) {
      const std::string_view k = key.str();
      if (std::find(known_.begin(), known_.end(), k) != known_.end()) continue;
      std::string message = "unknown key";
      std::string_view best;
      int best_distance = 1 << 30;
      for (const std::string_view candidate : known_) {
        const int d = EditDistance(k, candidate);
        if (d < best_distance) best_distance = d, best = candidate;
      }
      const int allowed = std::max<int>(2, static_cast<int>(k.size()) / 3);
      if (!best.empty() && best_distance <= allowed) {
        message += "; did you mean '" + std::string(best) + "'?";
      } else {
        message += "; expected one of";
        for (size_t i = 0; i < known_.size(); ++i) {
          message += (i ? ", " : " ") + std::string(known_[i]);
        }
      }
      ctx_.Error(PosOf(key.source().path ? key.source() : node.source()), PathOf(k), message);
    }
  }

 private:
  std::string PathOf(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  }

  void Error(const toml::node& at, const std::string& path, std::string message) {
    ctx_.Error(PosOf(at.source()), path, std::move(message));
  }

  bool ReadNumber(const toml::node& n, const std::string& path, const FieldMeta& meta,
                  double& out) {
    if (const auto* i = n.as_integer()) {
      out = static_cast<double>(i->get());
    } else if (const auto* f = n.as_floating_point()) {
      out = f->get();
    } else {
      Error(n, path, "expected a number, got " + TypeName(n));
      return false;
    }
    if (!std::isfinite(out)) {
      Error(n, path, "must be a finite number, got " + FormatNumber(out));
      return false;
    }
    if (!InRange(out, meta)) {
      Error(n, path, "must be " + RangeWords(meta) + ", got " + FormatNumber(out));
      return false;
    }
    return true;
  }

  void Read(const toml::node& n, const std::string& path, const FieldMeta& meta, double& out) {
    double v = 0.0;
    if (ReadNumber(n, path, meta, v)) out = v;
  }

  void Read(const toml::node& n, const std::string& path, const FieldMeta& meta,
            std::optional<double>& out) {
    double v = 0.0;
    if (ReadNumber(n, path, meta, v)) out = v;
  }

  void Read(const toml::node& n, const std::string& path, const FieldMeta& meta, int64_t& out) {
    if (const auto* f = n.as_floating_point()) {
      Error(n, path, "must be a whole number, got " + FormatNumber(f->get()));
      return;
    }
    const auto* i = n.as_integer();
    if (i == nullptr) {
      Error(n, path, "expected a whole number, got " + TypeName(n));
      return;
    }
    if (!InRange(static_cast<double>(i->get()), meta)) {
      Error(n, path, "must be " + RangeWords(meta) + ", got " + std::to_string(i->get()));
      return;
    }
    out = i->get();
  }

  void Read(const toml::node& n, const std::string& path, const FieldMeta&, bool& out) {
    const auto* b = n.as_boolean();
    if (b == nullptr) {
      Error(n, path, "expected true or false, got " + TypeName(n));
      return;
    }
    out = b->get();
  }

  void Read(const toml::node& n, const std::string& path, const FieldMeta& meta,
            std::string& out) {
    const auto* s = n.as_string();
    if (s == nullptr) {
      Error(n, path, "expected a string, got " + TypeName(n));
      return;
    }
    const std::string& v = s->get();
    if (!meta.choices.empty() &&
        std::find(meta.choices.begin(), meta.choices.end(), v) == meta.choices.end()) {
      Error(n, path, "must be one of " + DescribeValid(meta) + "; got " + FormatTomlString(v));
      return;
    }
    out = v;
  }

  // A list of strings, each one of meta's choices.
  void Read(const toml::node& n, const std::string& path, const FieldMeta& meta,
            std::vector<std::string>& out) {
    const auto* a = n.as_array();
    if (a == nullptr) {
      Error(n, path, "expected an array of strings, got " + TypeName(n));
      return;
    }
    std::vector<std::string> values;
    bool ok = true;
    for (size_t i = 0; i < a->size(); ++i) {
      std::string v;
      const size_t before = ctx_.diagnostics.size();
      Read((*a)[i], path + "[" + std::to_string(i) + "]", meta, v);
      ok = ok && ctx_.diagnostics.size() == before;
      values.push_back(v);
    }
    if (ok) out = std::move(values);
  }

  // A list of numbers, each checked against meta's range.
  void Read(const toml::node& n, const std::string& path, const FieldMeta& meta,
            std::vector<double>& out) {
    const auto* a = n.as_array();
    if (a == nullptr) {
      Error(n, path, "expected an array of numbers, got " + TypeName(n));
      return;
    }
    std::vector<double> values(a->size());
    bool ok = true;
    for (size_t i = 0; i < a->size(); ++i) {
      ok = ReadNumber((*a)[i], path + "[" + std::to_string(i) + "]", meta, values[i]) && ok;
    }
    if (ok) out = std::move(values);
  }

  // A fixed-length array of numbers; elements are checked against meta's range.
  template <size_t N>
  bool ReadArray(const toml::node& n, const std::string& path, const FieldMeta& meta,
                 std::array<double, N>& out) {
    const auto* a = n.as_array();
    if (a == nullptr) {
      Error(n, path, "expected an array of " + std::to_string(N) + " numbers, got " + TypeName(n));
      return false;
    }
    if (a->size() != N) {
      Error(n, path, "expected an array of " + std::to_string(N) + " numbers, got " +
                         std::to_string(a->size()));
      return false;
    }
    bool ok = true;
    for (size_t i = 0; i < N; ++i) {
      ok = ReadNumber((*a)[i], path + "[" + std::to_string(i) + "]", meta, out[i]) && ok;
    }
    return ok;
  }

  void Read(const toml::node& n, const std::string& path, const FieldMeta& meta, Vec6& out) {
    Vec6 v{};
    if (ReadArray(n, path, meta, v)) out = v;
  }

  void Read(const toml::node& n, const std::string& path, const FieldMeta& meta,
            std::optional<Vec6>& out) {
    Vec6 v{};
    if (ReadArray(n, path, meta, v)) out = v;
  }

  void Read(const toml::node& n, const std::string& path, const FieldMeta& meta,
            std::vector<KeyframeRow>& out) {
    const auto* a = n.as_array();
    if (a == nullptr) {
      Error(n, path, "expected an array of [t_s, theta_deg, phi_deg] rows, got " + TypeName(n));
      return;
    }
    std::vector<KeyframeRow> rows(a->size());
    bool ok = true;
    for (size_t i = 0; i < a->size(); ++i) {
      const std::string row_path = path + "[" + std::to_string(i) + "]";
      ctx_.sources[row_path] = PosOf((*a)[i].source());
      ok = ReadArray((*a)[i], row_path, meta, rows[i]) && ok;
    }
    if (ok) out = std::move(rows);
  }

  const toml::table& table_;
  std::string prefix_;
  Context& ctx_;
  std::vector<std::string_view> known_;
};

// Moves every node of `from` into `into`, merging tables that both have.
void Merge(toml::table& into, toml::table&& from) {
  for (auto&& [key, node] : from) {
    toml::node* existing = into.get(key.str());
    if (existing != nullptr && existing->is_table() && node.is_table()) {
      Merge(*existing->as_table(), std::move(*node.as_table()));
    } else {
      node.visit([&, &k = key](auto&& n) { into.insert_or_assign(k, std::move(n)); });
    }
  }
}

// toml++ 3.3.0 reaches __builtin_unreachable (undefined behaviour) when it tests a character of
// U+00A1…U+0499 or U+FAC6…U+FEFE for whitespace, which it does wherever it does not know it is inside a string or a
// comment (marzer/tomlplusplus #190, #295; fixed upstream in #305, after Debian 12's 3.3.0). So
// toml++ gets the text with no such character where it could look: outside strings and comments
// a non-ASCII character is an error (TOML allows them only there), in comments it becomes '?', in
// basic strings its \uXXXX escape (the same string), and in literal strings, which have no
// escapes, one of that range is an error. The lines stay as they are.
// Whether toml++ 3.3.0's is_non_ascii_horizontal_whitespace(cp) reaches TOML_UNREACHABLE: the
// same test as its generated code, returning where that code falls through to the default.
bool TomlppMisreads(char32_t cp) {
  if (cp <= 0xA0 || cp >= 0xFEFF || cp == 0x3000) return false;
  const uint64_t child = (static_cast<uint64_t>(cp) - 0xA0u) / 0x3FAu;
  if ((uint64_t{1} << child) & 0x7FFFFFFFFFFFF75Eull) return false;
  return child != 5 && child != 7;
}

// Where a scan of TOML text is: code, a comment, or one of the four kinds of string.
enum class TomlIn { kCode, kComment, kBasic, kLiteral, kMultiBasic, kMultiLiteral };

// The code point of the UTF-8 sequence at text[i] and its length in bytes; length 0 if not valid.
std::pair<char32_t, size_t> DecodeUtf8(std::string_view text, size_t i) {
  const auto byte = static_cast<unsigned char>(text[i]);
  const int extra = byte >= 0xF8 ? -1 : byte >= 0xF0 ? 3 : byte >= 0xE0 ? 2 : byte >= 0xC0 ? 1 : -1;
  char32_t cp = extra == 3 ? byte & 0x07u : extra == 2 ? byte & 0x0Fu : byte & 0x1Fu;
  bool valid = extra > 0 && i + static_cast<size_t>(extra) < text.size();
  for (int k = 1; valid && k <= extra; ++k) {
    const auto next = static_cast<unsigned char>(text[i + static_cast<size_t>(k)]);
    valid = (next & 0xC0) == 0x80;
    cp = (cp << 6) | (next & 0x3Fu);
  }
  if (!valid || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return {cp, 0};
  return {cp, static_cast<size_t>(extra) + 1};
}

// A non-ASCII character as toml++ reads it safely: '?' in a comment, an escape in a basic string,
// itself in a literal string; fails where it cannot be (outside strings, or misread).
Result<std::string> SafeNonAscii(TomlIn in, char32_t cp, std::string_view bytes) {
  if (in == TomlIn::kComment) return Result<std::string>::Of("?");
  if (in == TomlIn::kBasic || in == TomlIn::kMultiBasic) {
    char escape[16];
    std::snprintf(escape, sizeof escape, cp > 0xFFFF ? "\\U%08X" : "\\u%04X", static_cast<unsigned>(cp));
    return Result<std::string>::Of(escape);
  }
  if (TomlppMisreads(cp)) {
    char name[16];
    std::snprintf(name, sizeof name, "U+%04X", static_cast<unsigned>(cp));
    return Result<std::string>::Fail(std::string("toml++ 3.3.0 cannot read ") + name +
                                     " safely in a 'literal' string; write it in a \"basic\" string");
  }
  return Result<std::string>::Of(std::string(bytes));
}

// One ASCII character at text[i] (already copied to `out`, not a newline): where the scan goes on;
// an escape or the rest of a closing triple quote is copied too, and i moved past it.
TomlIn AfterAscii(TomlIn in, std::string_view text, size_t& i, std::string& out) {
  const char c = text[i];
  const auto starts = [&](std::string_view s) { return text.substr(i, s.size()) == s; };
  // copies the rest of a closing """ or ''' (up to two more quotes are content before it)
  const auto close = [&](char quote) {
    out += std::string(2, quote);
    i += 2;
    while (i + 1 < text.size() && text[i + 1] == quote) out += text[++i];
  };
  switch (in) {
    case TomlIn::kCode:
      if (c == '#') return TomlIn::kComment;
      if (c == '"' || c == '\'') {
        const bool multi = starts(std::string(3, c));
        if (multi) {
          out += std::string(2, c);
          i += 2;
        }
        return c == '"' ? (multi ? TomlIn::kMultiBasic : TomlIn::kBasic) : (multi ? TomlIn::kMultiLiteral : TomlIn::kLiteral);
      }
      return in;
    case TomlIn::kComment:
      return in;
    case TomlIn::kBasic:
    case TomlIn::kMultiBasic:
      if (c == '\\' && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) < 0x80 && text[i + 1] != '\n') {
        out += text[++i];  // an escaped character (a backslash before a newline stays)
        return in;
      }
      if (in == TomlIn::kBasic && c == '"') return TomlIn::kCode;
      if (in == TomlIn::kMultiBasic && starts("\"\"\"")) {
        close('"');
        return TomlIn::kCode;
      }
      return in;
    case TomlIn::kLiteral:
      return c == '\'' ? TomlIn::kCode : in;
    case TomlIn::kMultiLiteral:
      if (starts("\'\'\'")) {
        close('\'');
        return TomlIn::kCode;
      }
      return in;
  }
  return in;
}

// The text for toml++, or why it is refused, at its line and column (the caller names the file).
Result<std::string> SafeForToml(std::string_view in_text) {
  TomlIn in = TomlIn::kCode;
  Result<std::string> out = Result<std::string>::Of("");
  std::string& text = *out.value;
  text.reserve(in_text.size());
  int line = 1;
  size_t line_start = 0;
  const auto fail = [&](size_t i, std::string message) {
    int column = 1;
    for (size_t k = line_start; k < i; ++k) column += (static_cast<unsigned char>(in_text[k]) & 0xC0) != 0x80;
    return Result<std::string>{std::nullopt, {{"", line, column, "", std::move(message)}}};
  };
  for (size_t i = 0; i < in_text.size(); ++i) {
    const char c = in_text[i];
    if (static_cast<unsigned char>(c) >= 0x80) {
      if (in == TomlIn::kCode) {
        return fail(i, "a non-ASCII character outside a string or comment; TOML allows them only in quoted strings "
                       "and comments");
      }
      const auto [cp, length] = DecodeUtf8(in_text, i);
      if (length == 0) return fail(i, "not valid UTF-8");
      Result<std::string> safe = SafeNonAscii(in, cp, in_text.substr(i, length));
      if (!safe.ok()) return fail(i, safe.Message());
      text += *safe.value;
      i += length - 1;
      continue;
    }
    text += c;
    if (c == '\n') {
      ++line;
      line_start = i + 1;
      if (in == TomlIn::kComment || in == TomlIn::kBasic || in == TomlIn::kLiteral) in = TomlIn::kCode;
      continue;
    }
    in = AfterAscii(in, in_text, i, text);
  }
  return out;
}

// An override or setting of one exclusive key replaces the others of its group.
void DropExclusiveOthers(toml::table& root, std::string_view key) {
  for (const auto& group : kExclusiveKeys) {
    if (std::find(group.begin(), group.end(), key) == group.end()) continue;
    for (const std::string_view other : group) {
      if (other.empty() || other == key) continue;
      const size_t dot = other.find('.');
      if (toml::table* section = root[other.substr(0, dot)].as_table()) {
        section->erase(other.substr(dot + 1));
      }
    }
  }
}

// Puts one "key.path=VALUE" into the document; false (with a diagnostic) if it cannot. The
// override is parsed as the TOML line `key.path = VALUE` (a bare word becomes a string), so every
// node it makes names the override as its source.
bool ApplyOverride(toml::table& root, const std::string& text, Context& ctx) {
  const std::string origin = std::string(kOverridePrefix) + text;
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    ctx.diagnostics.push_back({origin, 0, 0, "", "expected KEY=VALUE, e.g. physics.altitude_km=355"});
    return false;
  }
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  // as TOML if it is TOML, else as a string
  toml::table line;
  std::string why;
  const auto parse = [&](const std::string& line_text) {
    const Result<std::string> safe = SafeForToml(line_text);
    if (!safe.ok()) {
      why = safe.diagnostics.front().message;
      return false;
    }
    try {
      line = toml::parse(*safe.value, origin);
      return true;
    } catch (const toml::parse_error& e) {
      why = std::string(e.description());
      return false;
    }
  };
  if (!parse(key + " = " + value) && !parse(key + " = " + FormatTomlString(value))) {
    ctx.diagnostics.push_back({origin, 0, 0, key, "not a key path: " + why});
    return false;
  }
  DropExclusiveOthers(root, key);
  Merge(root, std::move(line));
  return true;
}

// Sets one typed value at its key path, as an override would; false (with a diagnostic) if the
// path is no key path or passes through a value that is not a table.
bool ApplySetting(toml::table& root, const Setting& setting, Context& ctx) {
  std::vector<std::string> parts;
  for (size_t from = 0;;) {
    const size_t dot = setting.key.find('.', from);
    parts.push_back(setting.key.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
    ctx.diagnostics.push_back({ctx.file, 0, 0, setting.key, "not a key path"});
    return false;
  }
  DropExclusiveOthers(root, setting.key);
  toml::table* table = &root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* next = table->get(parts[i]);
    if (next == nullptr) next = &table->insert(parts[i], toml::table{}).first->second;
    if (!next->is_table()) {
      ctx.diagnostics.push_back({ctx.file, 0, 0, setting.key, parts[i] + " is not a table"});
      return false;
    }
    table = next->as_table();
  }
  if (const auto* number = std::get_if<double>(&setting.value)) {
    table->insert_or_assign(parts.back(), *number);
  } else {
    toml::array numbers;
    for (const double v : std::get<Vec6>(setting.value)) numbers.push_back(v);
    table->insert_or_assign(parts.back(), std::move(numbers));
  }
  return true;
}

// The plot strip that suits a scene's controller and truth model (docs/manual.md, "Frames").
std::vector<std::string> DefaultPlots(const SceneSpec& s) {
  if (const ControllerFamily* family = FamilyOf(s.controller.type)) return family->default_plots(s);
  // plates held or scripted
  const bool perturbed = s.physics.model == "perturbed";
  if (perturbed && !s.aero.enabled) return {"distance", "altitude"};
  if (perturbed) return {"control", "angles", "distance", "altitude"};
  return {"control", "angles", "distance"};
}

// Fills what depends on other keys: the altitude yields to a directly given radius or speed, and
// the plot strip defaults to what suits the controller.
void Resolve(SceneSpec& spec, const std::map<std::string, SourcePos>& sources) {
  PhysicsSpec& p = spec.physics;
  if ((p.orbit_radius_km || p.flow_speed_mps) && !sources.count("physics.altitude_km")) {
    p.altitude_km.reset();
  }
  if (!sources.count("view.plots")) spec.view.plots = DefaultPlots(spec);
}

}  // namespace

struct SceneDocument::Tree {
  toml::table root;
};

Result<SceneDocument> ParseSceneDocument(std::string_view text, const std::string& file,
                                         std::span<const std::string> overrides) {
  Result<SceneDocument> result;
  const Result<std::string> safe = SafeForToml(text);
  if (!safe.ok()) {
    Diagnostic d = safe.diagnostics.front();
    d.file = file;
    result.diagnostics.push_back(std::move(d));
    return result;
  }
  auto tree = std::make_shared<SceneDocument::Tree>();
  try {
    tree->root = toml::parse(*safe.value, file);
  } catch (const toml::parse_error& e) {
    const SourcePos at = PosOf(e.source());
    result.diagnostics.push_back({file, at.line, at.column, "", std::string(e.description())});
    return result;
  }
  Context ctx;
  ctx.file = file;
  for (const std::string& o : overrides) ApplyOverride(tree->root, o, ctx);
  SceneDocument document;
  document.file_ = file;
  document.tree_ = std::move(tree);
  document.override_diagnostics_ = std::move(ctx.diagnostics);  // reported with the keys' own, as read
  result.value = std::move(document);
  return result;
}

Result<SceneDocument> LoadSceneDocument(const std::string& path, std::span<const std::string> overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Result<SceneDocument>{std::nullopt, {{path, 0, 0, "", "is a folder, not a scene file"}}};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<SceneDocument>{std::nullopt, {{path, 0, 0, "", "cannot open the scene file"}}};
  std::ostringstream text;
  text << in.rdbuf();
  return ParseSceneDocument(text.str(), path, overrides);
}

Result<ParsedScene> ReadScene(const SceneDocument& document, std::span<const Setting> settings) {
  Context ctx;
  ctx.file = document.file_;
  ctx.diagnostics = document.override_diagnostics_;
  toml::table settled;
  const toml::table* root = &document.tree_->root;
  if (!settings.empty()) {
    settled = *root;  // a copy: the document stays the same for the next point
    for (const Setting& setting : settings) ApplySetting(settled, setting, ctx);
    root = &settled;
  }
  ParsedScene scene;
  scene.file = document.file_;
  Reader reader(*root, "", ctx);
  scene.spec.Visit(reader);
  reader.CheckUnknown();
  if (scene.spec.name.empty()) {
    // the file's stem
    const std::string& file = document.file_;
    const size_t slash = file.find_last_of('/');
    std::string stem = slash == std::string::npos ? file : file.substr(slash + 1);
    const size_t dot = stem.find_last_of('.');
    if (dot != std::string::npos && dot > 0) stem.resize(dot);
    scene.spec.name = stem;
  }
  Resolve(scene.spec, ctx.sources);
  scene.sources = std::move(ctx.sources);
  Result<ParsedScene> result;
  result.diagnostics = std::move(ctx.diagnostics);
  if (result.diagnostics.empty()) result.value = std::move(scene);
  return result;
}

Result<ParsedScene> ParseScene(std::string_view text, const std::string& file,
                               std::span<const std::string> overrides) {
  const Result<SceneDocument> document = ParseSceneDocument(text, file, overrides);
  if (!document.ok()) return {std::nullopt, document.diagnostics};
  return ReadScene(*document.value);
}

Result<ParsedScene> LoadScene(const std::string& path, std::span<const std::string> overrides) {
  const Result<SceneDocument> document = LoadSceneDocument(path, overrides);
  if (!document.ok()) return {std::nullopt, document.diagnostics};
  return ReadScene(*document.value);
}

}  // namespace aeroform
