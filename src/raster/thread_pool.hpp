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
// are done. When another job holds the pool, the caller does all of its work itself.
void parallel_for(int count, const std::function<void(int)>& task);

// A job the calling thread starts and goes on from: the workers take its indices while the caller
// does other work; join() takes what is left on the calling thread and waits for the rest. While
// it runs it holds the pool (other jobs run on their callers). Without workers, or when the pool is
// held, start() runs the whole job at once.
class BackgroundJob {
public:
    BackgroundJob() = default;
    ~BackgroundJob() { join(); }
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    void start(int count, std::function<void(int)> task);
    void join();
    bool running() const { return running_; }

private:
    std::function<void(int)> task_;
    int count_ = 0;
    bool running_ = false;
};

}  // namespace fixpipe::raster
