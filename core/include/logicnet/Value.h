#pragma once
// Values: immutable shared payloads that flow along links.

#include <climits>
#include <cstdint>
#include <memory>
#include <string>
#include <typeinfo>
#include <utility>

namespace inet {

/// When a value was captured, and which frame of its source it is. Live sources (cameras)
/// count nanoseconds from the Unix epoch, recordings keep the times they recorded, files count
/// from their start. A block's outputs carry the latest stamp of its inputs unless the block
/// sets its own (ProcessContext::setStamp), so a result says when its data was seen.
struct Stamp {
  static constexpr std::int64_t kNone = INT64_MIN;
  std::int64_t ns = kNone;  ///< capture time in nanoseconds; kNone: not stamped
  std::uint64_t seq = 0;    ///< frame number within the source, from 0
  bool valid() const { return ns != kNone; }
  double seconds() const { return static_cast<double>(ns) * 1e-9; }
  friend bool operator==(const Stamp&, const Stamp&) = default;
  /// "t=12.345678901 s #41", or "" when not stamped.
  std::string text() const;
};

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
  /// When the payload was captured (Stamp::valid() is false for an unstamped value). The
  /// stamp belongs to this handle, not to the shared payload.
  const Stamp& stamp() const { return stamp_; }
  void setStamp(const Stamp& s) { stamp_ = s; }
  /// The same payload (shared, not copied) and stamp as a value of data type `typeId` (a
  /// string that outlives the value): for a program that learns a value's type separately.
  Value withType(const char* typeId) const {
    Value v = *this;
    v.type_ = typeId;
    return v;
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
  Stamp stamp_;
};

}  // namespace inet
