#pragma once
// Values: immutable shared payloads that flow along links.

#include <cstdint>
#include <memory>
#include <string>
#include <typeinfo>
#include <utility>

namespace inet {

/// An immutable, shared, typed payload. Copying a Value never copies its payload, so a
/// fan-out to any number of inputs costs one reference count each.
///
///   Value v = Value::make<cv::Mat>(type::Image, image);
///   const cv::Mat& m = v.get<cv::Mat>();
class Value {
 public:
  Value() = default;

  /// Wraps `payload` (moved in) as a value of data type `typeId` (a type:: constant or a
  /// string that outlives the value, such as a registered type id).
  template <class T>
  static Value make(const char* typeId, T payload) {
    Value v;
    v.type_ = typeId;
    v.cpp_ = &typeid(T);
    v.data_ = std::make_shared<const T>(std::move(payload));
    return v;
  }
  /// Shares an existing payload.
  template <class T>
  static Value share(const char* typeId, std::shared_ptr<const T> payload) {
    Value v;
    v.type_ = typeId;
    v.cpp_ = &typeid(T);
    v.data_ = std::move(payload);
    return v;
  }

  bool empty() const { return !data_; }
  explicit operator bool() const { return static_cast<bool>(data_); }
  /// The data type id ("image", "double", ...), or "" when empty.
  const char* type() const { return type_ ? type_ : ""; }
  /// True when the payload is a T.
  template <class T>
  bool is() const {
    return cpp_ && *cpp_ == typeid(T);
  }
  /// The payload; throws std::bad_cast if it is not a T (use is<T>() first).
  template <class T>
  const T& get() const {
    if (!is<T>()) throw std::bad_cast();
    return *static_cast<const T*>(data_.get());
  }
  /// The payload as a shared pointer, for blocks that keep it (e.g. a history).
  template <class T>
  std::shared_ptr<const T> shared() const {
    if (!is<T>()) throw std::bad_cast();
    return std::static_pointer_cast<const T>(data_);
  }
  /// Identity of the payload (two values that share it compare equal).
  const void* identity() const { return data_.get(); }

  /// Numeric view of int, double and bool values; false if the value is not numeric.
  bool toDouble(double& out) const;
  /// One line about the value, as its type describes it (TypeInfo::describe): the number, the
  /// text, "image 640x480 CV_8UC3", "12 contours"; "<type> value" for a type that says nothing.
  std::string describe() const;

 private:
  const char* type_ = nullptr;
  const std::type_info* cpp_ = nullptr;
  std::shared_ptr<const void> data_;
};

}  // namespace inet
