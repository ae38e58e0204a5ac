#pragma once
// A controller family's scene section, [controller.<family>], held by the scene spec without the
// spec naming its type: the family's struct keeps its own `Visit` field list (engine/scene/spec.h),
// which the scene's readers and writers reach through FieldVisitor.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/scene/field_meta.h"

namespace aeroform {

/// A visitor of one section's fields: every type a field of a spec may have.
class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  virtual void Field(std::string_view key, double& value, const FieldMeta& meta) = 0;
  virtual void Field(std::string_view key, std::optional<double>& value, const FieldMeta& meta) = 0;
  virtual void Field(std::string_view key, int64_t& value, const FieldMeta& meta) = 0;
  virtual void Field(std::string_view key, bool& value, const FieldMeta& meta) = 0;
  virtual void Field(std::string_view key, std::string& value, const FieldMeta& meta) = 0;
  virtual void Field(std::string_view key, std::vector<std::string>& value, const FieldMeta& meta) = 0;
  virtual void Field(std::string_view key, std::vector<double>& value, const FieldMeta& meta) = 0;
  virtual void Field(std::string_view key, Vec6& value, const FieldMeta& meta) = 0;
  virtual void Field(std::string_view key, std::optional<Vec6>& value, const FieldMeta& meta) = 0;
  virtual void Field(std::string_view key, std::vector<KeyframeRow>& value, const FieldMeta& meta) = 0;
};

/// FieldVisitor over one of the scene's own visitors (the reader, the writers).
template <class V>
class FieldVisitorOf final : public FieldVisitor {
 public:
  explicit FieldVisitorOf(V& v) : v_(v) {}
  void Field(std::string_view k, double& x, const FieldMeta& m) override { v_.Field(k, x, m); }
  void Field(std::string_view k, std::optional<double>& x, const FieldMeta& m) override { v_.Field(k, x, m); }
  void Field(std::string_view k, int64_t& x, const FieldMeta& m) override { v_.Field(k, x, m); }
  void Field(std::string_view k, bool& x, const FieldMeta& m) override { v_.Field(k, x, m); }
  void Field(std::string_view k, std::string& x, const FieldMeta& m) override { v_.Field(k, x, m); }
  void Field(std::string_view k, std::vector<std::string>& x, const FieldMeta& m) override { v_.Field(k, x, m); }
  void Field(std::string_view k, std::vector<double>& x, const FieldMeta& m) override { v_.Field(k, x, m); }
  void Field(std::string_view k, Vec6& x, const FieldMeta& m) override { v_.Field(k, x, m); }
  void Field(std::string_view k, std::optional<Vec6>& x, const FieldMeta& m) override { v_.Field(k, x, m); }
  void Field(std::string_view k, std::vector<KeyframeRow>& x, const FieldMeta& m) override { v_.Field(k, x, m); }

 private:
  V& v_;
};

/// One family's section: a value (copies copy the section), of the family's spec type S.
class FamilySection {
 public:
  template <class S>
  static FamilySection Of(std::string_view key, S spec = {}) {
    FamilySection section;
    section.key_ = key;
    section.box_ = std::make_unique<Box<S>>(std::move(spec));
    return section;
  }

  FamilySection() = default;
  FamilySection(const FamilySection& other) : key_(other.key_), box_(other.box_ ? other.box_->Clone() : nullptr) {}
  FamilySection(FamilySection&& other) noexcept : key_(std::exchange(other.key_, {})), box_(std::move(other.box_)) {}
  FamilySection& operator=(const FamilySection& other) { return *this = FamilySection(other); }
  FamilySection& operator=(FamilySection&& other) noexcept {
    key_ = std::exchange(other.key_, {});
    box_ = std::move(other.box_);
    return *this;
  }

  /// The section's key under [controller], e.g. "lqr".
  std::string_view key() const { return key_; }

  /// Visits the family's fields with one of the scene's visitors.
  template <class V>
  void Visit(V& v) {
    FieldVisitorOf<V> erased(v);
    box_->Visit(erased);
  }

  /// The spec, if the section is of type S.
  template <class S>
  S* As() {
    auto* box = dynamic_cast<Box<S>*>(box_.get());
    return box ? &box->spec : nullptr;
  }
  template <class S>
  const S* As() const {
    const auto* box = dynamic_cast<const Box<S>*>(box_.get());
    return box ? &box->spec : nullptr;
  }

 private:
  struct BoxBase {
    virtual ~BoxBase() = default;
    virtual void Visit(FieldVisitor& v) = 0;
    virtual std::unique_ptr<BoxBase> Clone() const = 0;
  };
  template <class S>
  struct Box final : BoxBase {
    explicit Box(S s) : spec(std::move(s)) {}
    void Visit(FieldVisitor& v) override { spec.Visit(v); }
    std::unique_ptr<BoxBase> Clone() const override { return std::make_unique<Box>(spec); }
    S spec;
  };

  std::string_view key_;  // a literal of the family's declaration
  std::unique_ptr<BoxBase> box_;
};

/// The families' sections of one scene, by type; a family's section not yet made reads as its
/// defaults.
class FamilySections {
 public:
  /// The section of type S (its defaults when the scene has none).
  template <class S>
  const S& Get() const {
    for (const FamilySection& s : sections_) {
      if (const S* spec = s.As<S>()) return *spec;
    }
    static const S kDefaults{};
    return kDefaults;
  }

  /// The section of type S to change, made under `key` if the scene has none yet.
  template <class S>
  S& Edit(std::string_view key) {
    for (FamilySection& s : sections_) {
      if (S* spec = s.As<S>()) return *spec;
    }
    sections_.push_back(FamilySection::Of<S>(key));
    return *sections_.back().template As<S>();
  }

  /// The section under `key`, made by `make` if the scene has none yet.
  FamilySection& At(std::string_view key, FamilySection (*make)()) {
    for (FamilySection& s : sections_) {
      if (s.key() == key) return s;
    }
    sections_.push_back(make());
    return sections_.back();
  }

  /// Every section made so far.
  std::vector<FamilySection>& All() { return sections_; }

 private:
  std::vector<FamilySection> sections_;
};

}  // namespace aeroform
