// The fault layer as a Fast DDS ChainingTransport over UDPv4. It acts on receive only: the
// receiver knows who it is, and the RTPS header names the sender, so every link rule can be
// applied where the packet arrives. Sending is passed straight through.

#include <fourlegs/comms/fault_layer.hpp>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/TransportReceiverInterface.h>

#include <algorithm>
#include <condition_variable>
#include <map>
#include <queue>
#include <set>
#include <thread>
#include <vector>

namespace fourlegs::comms {

namespace {

namespace ft = eprosima::fastdds::rtps;
namespace rtps = eprosima::fastrtps::rtps;
using Clock = std::chrono::steady_clock;

class FaultTransportDescriptor : public ft::ChainingTransportDescriptor {
 public:
  FaultTransportDescriptor(std::shared_ptr<ft::TransportDescriptorInterface> low_level,
                           std::shared_ptr<FaultInjector> fault_injector)
      : ChainingTransportDescriptor(std::move(low_level)), injector(std::move(fault_injector)) {}
  ft::TransportInterface* create_transport() const override;

  std::shared_ptr<FaultInjector> injector;
};

class FaultTransport : public ft::ChainingTransport {
 public:
  explicit FaultTransport(const FaultTransportDescriptor& descriptor)
      : ChainingTransport(descriptor), descriptor_(descriptor), injector_(descriptor.injector) {}

  ~FaultTransport() override {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    if (scheduler_.joinable()) scheduler_.join();
    // The low-level transport's receive threads call receive(): stop them while this object
    // is still whole, not in the base class destructor.
    low_level_transport_.reset();
  }

  ft::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }

  bool OpenInputChannel(const rtps::Locator_t& locator, ft::TransportReceiverInterface* receiver,
                        uint32_t max_message_size) override {
    {
      std::lock_guard lock(mutex_);
      open_receivers_[locator] = receiver;
    }
    return ChainingTransport::OpenInputChannel(locator, receiver, max_message_size);
  }

  // Fast DDS destroys the receiver right after closing its channel, so no delayed message may
  // reach it afterwards: purge its queue entries and wait for a delivery in progress.
  bool CloseInputChannel(const rtps::Locator_t& locator) override {
    {
      std::unique_lock lock(mutex_);
      if (auto it = open_receivers_.find(locator); it != open_receivers_.end()) {
        ft::TransportReceiverInterface* closing = it->second;
        open_receivers_.erase(it);
        std::vector<Delayed> kept;
        while (!queue_.empty()) {
          if (queue_.top().receiver != closing) kept.push_back(queue_.top());
          queue_.pop();
        }
        queued_bytes_ = 0;
        for (auto& entry : kept) {
          queued_bytes_ += entry.data.size();
          queue_.push(std::move(entry));
        }
        changed_.wait(lock, [&] { return delivering_ != closing; });
      }
    }
    return low_level_transport_->CloseInputChannel(locator);
  }

  bool send(rtps::SenderResource* low_sender_resource, const rtps::octet* send_buffer, uint32_t send_buffer_size,
            rtps::LocatorsIterator* destination_locators_begin, rtps::LocatorsIterator* destination_locators_end,
            const Clock::time_point& timeout) override {
    return low_sender_resource->send(send_buffer, send_buffer_size, destination_locators_begin,
                                     destination_locators_end, timeout);
  }

  void receive(ft::TransportReceiverInterface* next_receiver, const rtps::octet* receive_buffer,
               uint32_t receive_buffer_size, const rtps::Locator_t& local_locator,
               const rtps::Locator_t& remote_locator) override {
    if (!injector_->active()) {
      next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator, remote_locator);
      return;
    }
    const FaultVerdict verdict = injector_->judge(receive_buffer, receive_buffer_size);
    if (verdict.action != FaultVerdict::Action::Pass) return;
    const int copies = verdict.duplicate ? 2 : 1;
    if (verdict.delay.count() == 0) {
      injector_->count_passed();
      if (verdict.duplicate) injector_->count_duplicated();
      for (int copy = 0; copy < copies; ++copy) {
        next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator, remote_locator);
      }
      return;
    }
    enqueue(Delayed{Clock::now() + verdict.delay, 0, next_receiver,
                    std::vector<uint8_t>(receive_buffer, receive_buffer + receive_buffer_size), local_locator,
                    remote_locator},
            copies);
  }

 private:
  struct Delayed {
    Clock::time_point due;
    uint64_t order;  // arrival order breaks ties, so equal delays keep their order
    ft::TransportReceiverInterface* receiver;
    std::vector<uint8_t> data;
    rtps::Locator_t local;
    rtps::Locator_t remote;
  };
  struct LaterFirst {
    bool operator()(const Delayed& a, const Delayed& b) const {
      return a.due != b.due ? a.due > b.due : a.order > b.order;
    }
  };

  void enqueue(Delayed entry, int copies) {
    {
      std::lock_guard lock(mutex_);
      const bool open = std::any_of(open_receivers_.begin(), open_receivers_.end(),
                                    [&](const auto& item) { return item.second == entry.receiver; });
      if (!open || stopping_) return;
      const size_t bytes = entry.data.size() * static_cast<size_t>(copies);
      if (queue_.size() + static_cast<size_t>(copies) > kDelayQueueMaxMessages ||
          queued_bytes_ + bytes > kDelayQueueMaxBytes) {
        injector_->count_delay_overflow();
        return;
      }
      injector_->count_delayed();
      if (copies > 1) injector_->count_duplicated();
      if (!scheduler_.joinable()) scheduler_ = std::thread([this] { run_scheduler(); });
      // The duplicates are copies; the last copy takes the message itself.
      for (int copy = 1; copy < copies; ++copy) {
        Delayed duplicate = entry;
        duplicate.order = next_order_++;
        queued_bytes_ += duplicate.data.size();
        queue_.push(std::move(duplicate));
      }
      if (copies > 0) {
        entry.order = next_order_++;
        queued_bytes_ += entry.data.size();
        queue_.push(std::move(entry));
      }
    }
    changed_.notify_all();
  }

  void run_scheduler() {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
      if (queue_.empty()) {
        changed_.wait(lock);
        continue;
      }
      const auto due = queue_.top().due;
      if (Clock::now() < due) {
        changed_.wait_until(lock, due);
        continue;
      }
      Delayed entry = queue_.top();
      queue_.pop();
      queued_bytes_ -= entry.data.size();
      delivering_ = entry.receiver;
      lock.unlock();
      entry.receiver->OnDataReceived(entry.data.data(), static_cast<uint32_t>(entry.data.size()), entry.local,
                                     entry.remote);
      lock.lock();
      delivering_ = nullptr;
      changed_.notify_all();
    }
  }

  FaultTransportDescriptor descriptor_;
  std::shared_ptr<FaultInjector> injector_;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::priority_queue<Delayed, std::vector<Delayed>, LaterFirst> queue_;
  size_t queued_bytes_ = 0;
  uint64_t next_order_ = 0;
  std::map<rtps::Locator_t, ft::TransportReceiverInterface*> open_receivers_;
  ft::TransportReceiverInterface* delivering_ = nullptr;
  bool stopping_ = false;
  std::thread scheduler_;  // started with the first delayed message
};

ft::TransportInterface* FaultTransportDescriptor::create_transport() const { return new FaultTransport(*this); }

}  // namespace

std::shared_ptr<ft::TransportDescriptorInterface> make_fault_transport(
    std::shared_ptr<ft::TransportDescriptorInterface> low_level, std::shared_ptr<FaultInjector> injector) {
  return std::make_shared<FaultTransportDescriptor>(std::move(low_level), std::move(injector));
}

bool is_fault_transport(const ft::TransportDescriptorInterface& descriptor) {
  return dynamic_cast<const FaultTransportDescriptor*>(&descriptor) != nullptr;
}

}  // namespace fourlegs::comms
