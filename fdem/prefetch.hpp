// prefetch_line: a software prefetch the compiler keeps (used by the joint and node kernels).
#pragma once

namespace jetgroove::fdem {

// GCC 12 removed loops of __builtin_prefetch alone (most likely as effect-free loops,
// -ffinite-loops): the node kernels' joint slot prefetches of sessions 3-4 were not in the
// binary at all (objdump, session 5). An asm statement is an effect it cannot delete.
inline void prefetch_line(const void* p) {
#if defined(__x86_64__)
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(p)));
#else
  __builtin_prefetch(p);
#endif
}

}  // namespace jetgroove::fdem
