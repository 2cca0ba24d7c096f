#include "core/deep_stack.h"

#include <pthread.h>

#include <exception>

#include "core/error.h"

namespace dlls {
namespace {

struct Job {
    const std::function<void()> *work;
    std::exception_ptr error;
};

void *runJob(void *arg) {
    Job &job = *static_cast<Job *>(arg);
    try {
        (*job.work)();
    } catch (...) {
        job.error = std::current_exception();
    }
    return nullptr;
}

}  // namespace

void runOnDeepStack(const std::function<void()> &work) {
    Job job{&work, nullptr};
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0) throw Error(ErrorCode::OutOfMemory, "cannot start a thread");
    pthread_attr_setstacksize(&attr, kDeepStackBytes);
    pthread_t thread;
    const int started = pthread_create(&thread, &attr, runJob, &job);
    pthread_attr_destroy(&attr);
    if (started != 0) throw Error(ErrorCode::OutOfMemory, "cannot start a thread for librsvg");
    pthread_join(thread, nullptr);
    if (job.error) std::rethrow_exception(job.error);
}

}  // namespace dlls
