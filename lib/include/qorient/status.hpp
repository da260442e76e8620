// Errors without exceptions: qorient::status and qorient::result<V>, returned by every function whose input can be
// unusable (zero-length vectors, zero quaternions, non-rotation matrices). A result always holds a defined value:
// on error it is the documented fallback (the zero vector, the identity rotation), never NaN.
#ifndef QORIENT_STATUS_HPP
#define QORIENT_STATUS_HPP

#include <cstdint>

namespace qorient {

enum class status : std::uint8_t {
  ok = 0,
  zero_length,   // the input vector or quaternion has zero length: it has no direction
  not_finite,    // a float input holds NaN or infinity
  not_rotation,  // a matrix is too far from a rotation (or degenerate) to be made one
};

// value: the answer, or the documented fallback when code != status::ok.
template <typename V>
struct [[nodiscard]] result {
  V value;
  status code;
  constexpr bool ok() const noexcept { return code == status::ok; }
};

}  // namespace qorient

#endif
