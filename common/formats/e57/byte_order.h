#ifndef SCANFORGE_COMMON_FORMATS_E57_BYTE_ORDER_H_
#define SCANFORGE_COMMON_FORMATS_E57_BYTE_ORDER_H_

// Fixed-width integers in E57's byte orders: everything little-endian except the page checksum.
// memcpy keeps unaligned access defined; compilers turn it into one load or store.

#include <cstdint>
#include <cstring>

namespace scanforge::e57 {

template <typename T>
inline T LoadLittle(const void* p) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "little-endian hosts only");
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <typename T>
inline void StoreLittle(void* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

inline uint32_t LoadBig32(const void* p) { return __builtin_bswap32(LoadLittle<uint32_t>(p)); }
inline void StoreBig32(void* p, uint32_t v) { StoreLittle(p, __builtin_bswap32(v)); }

}  // namespace scanforge::e57

#endif  // SCANFORGE_COMMON_FORMATS_E57_BYTE_ORDER_H_
