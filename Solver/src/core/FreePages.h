// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file FreePages.h
/// @brief ReleaseFreePages: the heap's free pages handed back to the system.

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace jointmesh::detail {

/// Hands the heap's free pages back to the system: glibc keeps freed small blocks (the joints'
/// meshes, the working lists) resident, and what is freed at the end of a run would otherwise
/// stay in the process's resident set while the caller converts the result. Elsewhere a no-op.
inline void ReleaseFreePages() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

}  // namespace jointmesh::detail
