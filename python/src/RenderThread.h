#pragma once
// One thread that owns the GL context and runs every GL call of a nacre.Renderer. A GL context is
// current on one thread only, and Python may call a renderer from any thread (the GIL is released
// while it renders): each call hands its work to this thread and waits for it, so the context never
// moves and two calls never interleave their GL commands.

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>
#include <type_traits>

namespace nacre::python {

class RenderThread {
  public:
    RenderThread();
    // Runs the jobs already queued, then joins.
    ~RenderThread();
    RenderThread(const RenderThread&) = delete;
    RenderThread& operator=(const RenderThread&) = delete;

    // Runs `job` on the thread and returns its result, or rethrows its exception in the caller. From
    // the thread itself (a job that runs another) it runs at once.
    template <class Job> std::invoke_result_t<Job> run(Job&& job) {
        using Result = std::invoke_result_t<Job>;
        if (std::this_thread::get_id() == thread_.get_id()) return job();
        std::packaged_task<Result()> task(std::forward<Job>(job));
        std::future<Result> result = task.get_future();
        post([&task] { task(); });
        return result.get();
    }

  private:
    void post(std::function<void()> job);
    void loop();

    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::function<void()>> jobs_;
    bool stopping_ = false;
    std::thread thread_;
};

} // namespace nacre::python
