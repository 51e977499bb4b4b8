#pragma once
#include <cstring>
#include <memory>
#include <string>
#include <utility>

#include "homesight/error.h"

namespace homesight {

// Every type that travels on an edge has a stable name, declared next to the type with
// HOMESIGHT_TYPE_NAME. We never use typeid().name(): it differs between compilers and builds.
template <class T>
struct TypeName;

#define HOMESIGHT_TYPE_NAME(T, NAME)           \
  template <>                                  \
  struct TypeName<T> {                         \
    static constexpr const char* value = NAME; \
  }

// An immutable, type-erased payload: cheap to copy (one shared_ptr), safe to share between
// threads and between the nodes that consume it.
class Value {
 public:
  Value() = default;

  template <class T>
  static Value make(T v) {
    return Value(std::make_shared<const T>(std::move(v)), TypeName<T>::value);
  }
  template <class T>
  static Value wrap(std::shared_ptr<const T> p) {
    return Value(std::move(p), TypeName<T>::value);
  }

  bool empty() const { return !data_; }
  // The stable type name ("" when empty).
  const char* type() const { return type_; }

  template <class T>
  bool is() const {
    return data_ && std::strcmp(type_, TypeName<T>::value) == 0;
  }
  template <class T>
  const T& get() const {
    check(TypeName<T>::value);
    return *static_cast<const T*>(data_.get());
  }
  template <class T>
  std::shared_ptr<const T> ptr() const {
    check(TypeName<T>::value);
    return std::static_pointer_cast<const T>(data_);
  }
  const void* raw() const { return data_.get(); }

 private:
  Value(std::shared_ptr<const void> d, const char* type) : data_(std::move(d)), type_(type) {}
  void check(const char* wanted) const;

  std::shared_ptr<const void> data_;
  const char* type_ = "";  // points at a string literal from HOMESIGHT_TYPE_NAME
};

}  // namespace homesight
