#include "core/deep_stack.h"

#include <pthread.h>

#include <condition_variable>
#include <exception>
#include <mutex>
#include <vector>

#include "core/error.h"

namespace dlls {
namespace {

// One deep-stack thread and the job it runs. A caller owns it from taking it off the idle list
// until it puts it back.
struct Worker {
    std::mutex mutex;
    std::condition_variable wake;
    const std::function<void()> *work = nullptr;
    std::exception_ptr error;
    bool finished = false, exit = false;
};

constexpr size_t kMaxIdle = 4;  // parked threads kept (each has reserved, not touched, stack)

std::mutex poolMutex;
std::vector<Worker *> idle;
thread_local bool onDeepStack = false;  // this thread is a deep-stack worker

void *workerLoop(void *arg) {
    onDeepStack = true;
    Worker &w = *static_cast<Worker *>(arg);
    std::unique_lock lock(w.mutex);
    for (;;) {
        w.wake.wait(lock, [&] { return w.work || w.exit; });
        if (w.exit) break;
        const std::function<void()> *work = w.work;
        lock.unlock();
        std::exception_ptr error;
        try {
            (*work)();
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        w.error = error;
        w.work = nullptr;
        w.finished = true;
        w.wake.notify_all();
    }
    lock.unlock();
    delete &w;
    return nullptr;
}

Worker *startWorker() {
    auto *w = new Worker;
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0) {
        delete w;
        throw Error(ErrorCode::OutOfMemory, "cannot start a thread");
    }
    pthread_attr_setstacksize(&attr, kDeepStackBytes);
    pthread_attr_setdetachstate(&attr, PTHREAD_CREATE_DETACHED);
    pthread_t thread;
    const int started = pthread_create(&thread, &attr, workerLoop, w);
    pthread_attr_destroy(&attr);
    if (started != 0) {
        delete w;
        throw Error(ErrorCode::OutOfMemory, "cannot start a thread for librsvg");
    }
    return w;
}

// A forked child has none of the parent's threads: it must not wait for a parked one.
void forgetIdleAfterFork() {
    new (&poolMutex) std::mutex;
    idle.clear();  // their Worker objects belong to threads that do not exist here
}

}  // namespace

void runOnDeepStack(const std::function<void()> &work) {
    static const bool atForkRegistered = [] {
        pthread_atfork(nullptr, nullptr, forgetIdleAfterFork);
        return true;
    }();
    (void)atForkRegistered;
    if (onDeepStack) {  // already on a deep stack (a loop of calls moved there at once)
        work();
        return;
    }
    Worker *w = nullptr;
    {
        std::lock_guard lock(poolMutex);
        if (!idle.empty()) {
            w = idle.back();
            idle.pop_back();
        }
    }
    if (!w) w = startWorker();
    std::exception_ptr error;
    {
        std::unique_lock lock(w->mutex);
        w->finished = false;
        w->work = &work;
        w->wake.notify_all();
        w->wake.wait(lock, [&] { return w->finished; });
        error = w->error;
        w->error = nullptr;
    }
    bool parked = false;
    {
        std::lock_guard lock(poolMutex);
        if (idle.size() < kMaxIdle) {
            idle.push_back(w);
            parked = true;
        }
    }
    if (!parked) {
        std::lock_guard lock(w->mutex);
        w->exit = true;
        w->wake.notify_all();
    }
    if (error) std::rethrow_exception(error);
}

}  // namespace dlls
