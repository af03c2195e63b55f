// The rasterizer's worker threads (FIXPIPE_THREADS, default: the number of cores). Work is handed
// out as indices (tiles); which thread takes which index never changes the picture, because every
// pixel belongs to exactly one tile and a tile draws its primitives in order (raster/scene.hpp).
#pragma once

#include <functional>

namespace fixpipe::raster {

// Threads that rasterize, the calling thread included: FIXPIPE_THREADS (1..64) when set and
// valid, else the hardware's concurrency. Read once.
int rasterizer_threads();

// Runs task(i) for every i in [0, count) on the pool and the calling thread, and returns when all
// are done. When another thread's job holds the pool, the caller does all of its work itself.
void parallel_for(int count, const std::function<void(int)>& task);

}  // namespace fixpipe::raster
