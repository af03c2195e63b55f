#include "raster/thread_pool.hpp"

#include <atomic>
#include <charconv>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

namespace fixpipe::raster {

namespace {

int threads_from_environment() {
    if (const char* s = std::getenv("FIXPIPE_THREADS")) {
        int n = 0;
        const char* end = s + std::strlen(s);
        auto [p, ec] = std::from_chars(s, end, n);
        if (ec == std::errc() && p == end && n >= 1 && n <= 64) return n;
    }
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 ? 1 : static_cast<int>(hw > 64 ? 64 : hw);
}

class Pool {
public:
    explicit Pool(int workers) {
        for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
    }
    ~Pool() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        for (std::thread& t : threads_) t.join();
    }

    // The pool is held by one job at a time (a flag, not a mutex: a background job may be joined
    // after its context moved to another thread).
    bool try_acquire() {
        if (threads_.empty()) return false;
        bool expected = false;
        return held_.compare_exchange_strong(expected, true, std::memory_order_acquire);
    }
    void release() { held_.store(false, std::memory_order_release); }

    // Hands the job to the workers (the pool is held).
    void begin(int count, const std::function<void(int)>* task) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            task_ = task;
            count_ = count;
            next_.store(0, std::memory_order_relaxed);
            ++generation_;
        }
        wake_.notify_all();
    }
    // Takes the job's remaining indices, then waits for the workers inside it and releases the pool.
    void join(const std::function<void(int)>& task, int count) {
        for (int i; (i = next_.fetch_add(1, std::memory_order_relaxed)) < count;) task(i);
        // Close the job to latecomers first, then wait for the workers inside it: only then may
        // the next job reset the counter.
        {
            std::unique_lock<std::mutex> lock(mutex_);
            task_ = nullptr;
            done_.wait(lock, [this] { return busy_ == 0; });
        }
        release();
    }

    void run(int count, const std::function<void(int)>& task) {
        if (!try_acquire()) {
            for (int i = 0; i < count; ++i) task(i);
            return;
        }
        begin(count, &task);
        join(task, count);
    }

private:
    void work() {
        std::uint64_t seen = 0;
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            const std::function<void(int)>* task = task_;
            if (!task) continue;  // woke after the job was closed
            const int count = count_;
            ++busy_;
            lock.unlock();
            for (int i; (i = next_.fetch_add(1, std::memory_order_relaxed)) < count;) (*task)(i);
            lock.lock();
            if (--busy_ == 0) done_.notify_all();
        }
    }

    std::atomic<bool> held_{false};  // one job at a time
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::vector<std::thread> threads_;
    const std::function<void(int)>* task_ = nullptr;
    int count_ = 0, busy_ = 0;
    std::atomic<int> next_{0};
    std::uint64_t generation_ = 0;
    bool stop_ = false;
};

Pool& pool() {
    static Pool p(rasterizer_threads() - 1);
    return p;
}

}  // namespace

void BackgroundJob::start(int count, std::function<void(int)> task) {
    join();
    if (count <= 0) return;
    if (rasterizer_threads() == 1 || !pool().try_acquire()) {
        for (int i = 0; i < count; ++i) task(i);
        return;
    }
    task_ = std::move(task);
    running_ = true;
    count_ = count;
    pool().begin(count, &task_);
}

void BackgroundJob::join() {
    if (!running_) return;
    pool().join(task_, count_);
    running_ = false;
    task_ = nullptr;
}

int rasterizer_threads() {
    static const int n = threads_from_environment();
    return n;
}

void parallel_for(int count, const std::function<void(int)>& task) {
    if (count <= 0) return;
    if (count == 1 || rasterizer_threads() == 1) {
        for (int i = 0; i < count; ++i) task(i);
        return;
    }
    pool().run(count, task);
}

}  // namespace fixpipe::raster
