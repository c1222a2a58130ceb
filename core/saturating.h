// Integer sums and differences that stop at the type's limits instead of overflowing: for values
// read from logs, packets and command lines, which may be absurd but must never make arithmetic
// undefined (a duration of INT64_MAX ns plus another stays INT64_MAX).
#pragma once
#include <concepts>
#include <limits>

namespace vsss {

template <std::signed_integral T>
constexpr T saturating_add(T a, T b) {
  T sum{};
  if (!__builtin_add_overflow(a, b, &sum)) return sum;
  return b > 0 ? std::numeric_limits<T>::max() : std::numeric_limits<T>::min();
}

template <std::signed_integral T>
constexpr T saturating_sub(T a, T b) {
  T difference{};
  if (!__builtin_sub_overflow(a, b, &difference)) return difference;
  return b < 0 ? std::numeric_limits<T>::max() : std::numeric_limits<T>::min();
}

}  // namespace vsss
