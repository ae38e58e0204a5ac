// The resolved scene (TOML) and the schema table, driven by the specs' Visit field lists.
#include "engine/scene/format.h"
#include "engine/scene/scene.h"

namespace aeroform {
namespace {

std::string ValueText(double v) { return FormatTomlFloat(v); }
std::string ValueText(int64_t v) { return std::to_string(v); }
std::string ValueText(bool v) { return v ? "true" : "false"; }
std::string ValueText(const std::string& v) { return FormatTomlString(v); }
template <size_t N>
std::string ValueText(const std::array<double, N>& v) {
  std::string s = "[";
  for (size_t i = 0; i < N; ++i) s += (i ? ", " : "") + FormatTomlFloat(v[i]);
  return s + "]";
}
std::string ValueText(const std::vector<std::string>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatTomlString(v[i]);
  return s + "]";
}
std::string ValueText(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatTomlFloat(v[i]);
  return s + "]";
}
std::string ValueText(const std::vector<KeyframeRow>& rows) {
  std::string s = "[";
  for (size_t i = 0; i < rows.size(); ++i) s += (i ? ", " : "") + ValueText(rows[i]);
  return s + "]";
}

// Writes one struct's fields as `key = value` lines, then its sections as [tables].
class Writer {
 public:
  explicit Writer(std::string prefix, std::string kind = "") : prefix_(std::move(prefix)), kind_(std::move(kind)) {}

  template <class T>
  void Field(std::string_view key, const T& value, const FieldMeta&) {
    fields_ += std::string(key) + " = " + ValueText(value) + "\n";
  }
  template <class T>
  void Field(std::string_view key, const std::optional<T>& value, const FieldMeta& meta) {
    if (value) Field(key, *value, meta);  // an unset option stays unset
  }

  template <class S>
  void Section(std::string_view key, S& sub) {
    // a study holds only [study] and [view]; a run no [study]
    if (prefix_.empty() && !kind_.empty() && key != "view" && (kind_ == "study") != (key == "study")) return;
    Writer w(prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key));
    sub.Visit(w);
    if (!w.fields_.empty()) sections_ += "\n[" + w.prefix_ + "]\n" + w.fields_;
    sections_ += w.sections_;
  }

  std::string Text() const { return fields_ + sections_; }

 private:
  std::string prefix_;
  std::string kind_;  // the scene's kind, at the top level
  std::string fields_;
  std::string sections_;
};

std::string TypeText(double) { return "number"; }
std::string TypeText(int64_t) { return "integer"; }
std::string TypeText(bool) { return "boolean"; }
std::string TypeText(const std::string&) { return "string"; }
std::string TypeText(const Vec6&) { return "6 numbers"; }
std::string TypeText(const std::vector<KeyframeRow>&) { return "list of [t, θ, φ]"; }
std::string TypeText(const std::vector<std::string>&) { return "list of strings"; }
std::string TypeText(const std::vector<double>&) { return "list of numbers"; }

// Writes one Markdown row per field.
class SchemaWriter {
 public:
  explicit SchemaWriter(std::string prefix) : prefix_(std::move(prefix)) {}

  template <class T>
  void Field(std::string_view key, const T& value, const FieldMeta& meta) {
    Row(key, TypeText(value), ValueText(value), meta);
  }
  template <class T>
  void Field(std::string_view key, const std::optional<T>& value, const FieldMeta& meta) {
    Row(key, TypeText(value.value_or(T{})) + ", optional", value ? ValueText(*value) : "unset",
        meta);
  }

  template <class S>
  void Section(std::string_view key, S& sub) {
    SchemaWriter w(prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key));
    sub.Visit(w);
    rows_ += w.rows_;
  }

  const std::string& Rows() const { return rows_; }

 private:
  void Row(std::string_view key, const std::string& type, const std::string& def,
           const FieldMeta& meta) {
    const std::string path = prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
    const std::string valid = DescribeValid(meta);
    rows_ += "| `" + path + "` | " + type + " | " + std::string(meta.unit) + " | `" + def +
             "` | " + valid + " | " + std::string(meta.doc) + " |\n";
  }

  std::string prefix_;
  std::string rows_;
};

}  // namespace

std::string ResolvedToml(const SceneSpec& spec) {
  SceneSpec copy = spec;  // Visit takes a mutable reference; the writer only reads
  Writer w("", spec.kind);
  copy.Visit(w);
  return "# aeroform resolved scene: every key with its value, defaults filled in\n" + w.Text();
}

std::string SchemaMarkdown() {
  SceneSpec defaults;
  SchemaWriter w("");
  defaults.Visit(w);
  return "| key | type | unit | default | valid | meaning |\n"
         "|---|---|---|---|---|---|\n" +
         w.Rows();
}

}  // namespace aeroform
