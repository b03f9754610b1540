// Workspaces made once and reused (Crocoddyl's createData, acados' memory sized before solving): a const model that
// several threads plan with at once keeps a pool of them, and each plan borrows one for its duration, so that a
// workspace is made once per thread that ever plans at the same time, not once per plan.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace eyeplant {

template <class T>
class WorkspacePool {
 public:
  explicit WorkspacePool(std::function<std::unique_ptr<T>()> make) : make_(std::move(make)) {}
  WorkspacePool(const WorkspacePool&) = delete;
  WorkspacePool& operator=(const WorkspacePool&) = delete;

  // A workspace borrowed until the lease ends; the pool must outlive its leases.
  class Lease {
   public:
    Lease() = default;
    Lease(WorkspacePool* pool, std::unique_ptr<T> w) : pool_(pool), w_(std::move(w)) {}
    Lease(Lease&&) noexcept = default;
    Lease& operator=(Lease&& o) noexcept {
      give_back();
      pool_ = o.pool_;
      w_ = std::move(o.w_);
      return *this;
    }
    ~Lease() { give_back(); }
    explicit operator bool() const { return w_ != nullptr; }
    T& operator*() const { return *w_; }
    T* operator->() const { return w_.get(); }

   private:
    void give_back() {
      if (w_) pool_->put(std::move(w_));
    }
    WorkspacePool* pool_ = nullptr;
    std::unique_ptr<T> w_;
  };

  Lease acquire() {
    {
      std::lock_guard lock(mutex_);
      if (!free_.empty()) {
        std::unique_ptr<T> w = std::move(free_.back());
        free_.pop_back();
        return {this, std::move(w)};
      }
    }
    return {this, make_()};
  }

 private:
  void put(std::unique_ptr<T> w) {
    std::lock_guard lock(mutex_);
    free_.push_back(std::move(w));
  }
  std::function<std::unique_ptr<T>()> make_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<T>> free_;
};

}  // namespace eyeplant
