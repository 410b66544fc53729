// Typed writers and readers. Readers queue what arrives from the middleware's listener thread
// and wake waiters through a condition variable: no polling. A reader may also call a hook of
// its owner's on that thread, which can then answer without waking a thread of its own. Every
// wait has a deadline and also returns when the process is asked to stop.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <mutex>
#include <thread>

#include "subtask/dds/participant.hpp"
#include "subtask/dds/stop.hpp"

namespace subtask::dds {

using Clock = std::chrono::steady_clock;

enum class Wait { ok, timeout, stopped };

// Waits on `cv` until `ready()` or the deadline or a stop request; the slices let a signal
// handler's stop flag be seen without a notify (a handler may not touch a mutex).
template <typename Ready>
Wait wait_until(std::condition_variable& cv, std::unique_lock<std::mutex>& lock,
                Clock::time_point deadline, Ready ready) {
  constexpr auto kSlice = std::chrono::milliseconds(50);
  while (!ready()) {
    if (stop_requested()) return Wait::stopped;
    const auto now = Clock::now();
    if (now >= deadline) return Wait::timeout;
    cv.wait_until(lock, std::min(deadline, now + kSlice));
  }
  return Wait::ok;
}

// How many peers an endpoint has matched, updated from the listener, waited on with a deadline.
class MatchCounter {
 public:
  void set(int count) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      matched_ = count;
    }
    cv_.notify_all();
  }
  int get() {
    std::lock_guard<std::mutex> lock(mutex_);
    return matched_;
  }
  // Waits until `ready(count matched)`.
  template <typename Ready>
  Wait wait(Clock::time_point deadline, Ready ready) {
    std::unique_lock<std::mutex> lock(mutex_);
    return wait_until(cv_, lock, deadline, [&] { return ready(matched_); });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  int matched_ = 0;
};

template <typename Msg, typename PubSub>
class Writer : public eprosima::fastdds::dds::DataWriterListener {
 public:
  Writer(Participant& p, const std::string& topic, const eprosima::fastdds::dds::DataWriterQos& qos)
      : Writer(p, topic, eprosima::fastdds::dds::TypeSupport(new PubSub()), qos) {}
  // write() waiting up to `patience` [s] on a full history, in attempts of the QoS's
  // max_blocking_time (try_write() makes one).
  Writer(Participant& p, const std::string& topic, const eprosima::fastdds::dds::DataWriterQos& qos, double patience)
      : Writer(p, topic, qos) {
    blocking_ = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(patience));
  }
  // With a type support made by the caller (a RawType: PubSub is then RawType, Msg RawSample).
  Writer(Participant& p, const std::string& topic, eprosima::fastdds::dds::TypeSupport type,
         const eprosima::fastdds::dds::DataWriterQos& qos)
      : publisher_(p.publisher()) {
    writer_ = publisher_->create_datawriter(p.topic(topic, type), qos, this);
    if (!writer_) throw DdsError("could not create a writer on '" + p.config().topic_name(topic) + "'" + p.refusal_hint());
    blocking_ = std::chrono::duration_cast<Clock::duration>(
        std::chrono::nanoseconds(qos.reliability().max_blocking_time.to_ns()));
  }
  ~Writer() override { publisher_->delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // One attempt: false if the history stayed full for the QoS's max_blocking_time.
  bool try_write(Msg& sample) { return writer_->write(&sample); }

  // False if the sample could not be written within the QoS's max_blocking_time (or the
  // patience given).
  bool write(Msg& sample) {
    const auto deadline = Clock::now() + blocking_;
    // Fast DDS 2.9 can fail a KEEP_ALL VOLATILE write at once while it was blocked on a full
    // history: when the reader it waited for goes away, the history empties under it (what
    // every remaining reader acknowledged is dropped) and the wait reports failure. The
    // history has room then, so the write is tried again until the deadline.
    for (int attempt = 0;; ++attempt) {
      if (writer_->write(&sample)) return true;
      if (Clock::now() >= deadline) return false;
      if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  // Waits (up to timeout_s) until every matched reader has acknowledged every sample.
  bool wait_acknowledged(double timeout_s) {
    const auto whole = static_cast<int32_t>(timeout_s);
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               whole, static_cast<uint32_t>((timeout_s - whole) * 1e9))) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  // Waits until at least `count` readers have matched.
  Wait wait_matched(int count, Clock::time_point deadline) {
    return matched_.wait(deadline, [count](int n) { return n >= count; });
  }
  // Waits until at most `count` readers are left.
  Wait wait_left(int count, Clock::time_point deadline) {
    return matched_.wait(deadline, [count](int n) { return n <= count; });
  }
  int matched() { return matched_.get(); }

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& info) override {
    matched_.set(info.current_count);
  }

 private:
  eprosima::fastdds::dds::Publisher* publisher_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  Clock::duration blocking_{};  // how long write() tries
  MatchCounter matched_;
};

template <typename Msg, typename PubSub>
class Reader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  Reader(Participant& p, const std::string& topic, const eprosima::fastdds::dds::DataReaderQos& qos)
      : Reader(p, topic, eprosima::fastdds::dds::TypeSupport(new PubSub()), qos) {}
  // Calling `on_arrival` on the middleware's thread each time samples have been queued (not
  // under the queue's lock, so it may take them).
  Reader(Participant& p, const std::string& topic, const eprosima::fastdds::dds::DataReaderQos& qos,
         std::function<void()> on_arrival)
      : Reader(p, topic, eprosima::fastdds::dds::TypeSupport(new PubSub()), qos, std::move(on_arrival)) {}
  // With a type support made by the caller, as for Writer.
  Reader(Participant& p, const std::string& topic, eprosima::fastdds::dds::TypeSupport type,
         const eprosima::fastdds::dds::DataReaderQos& qos, std::function<void()> on_arrival = nullptr)
      : on_arrival_(std::move(on_arrival)), subscriber_(p.subscriber()) {
    reader_ = subscriber_->create_datareader(p.topic(topic, type), qos, this);
    if (!reader_) throw DdsError("could not create a reader on '" + p.config().topic_name(topic) + "'" + p.refusal_hint());
  }
  // On the samples of step `from` on, then those of the step given to pass_from() on.
  Reader(Participant& p, const std::string& topic, const eprosima::fastdds::dds::DataReaderQos& qos,
         std::int64_t from)
      : subscriber_(p.subscriber()) {
    eprosima::fastdds::dds::TypeSupport type(new PubSub());
    filtered_ = p.steps_from(topic, type, from);
    reader_ = subscriber_->create_datareader(filtered_, qos, this);
    if (!reader_) throw DdsError("could not create a reader on '" + p.config().topic_name(topic) + "'" + p.refusal_hint());
  }
  ~Reader() override { subscriber_->delete_datareader(reader_); }

  // Moves a filtered reader's first step (the writers learn it through discovery, so older
  // samples may still come for a while).
  void pass_from(std::int64_t k) {
    if (filtered_->set_expression_parameters({std::to_string(k)}) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      throw DdsError("could not move the filter of '" + filtered_->get_name() + "'");
    }
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // The oldest queued sample, waiting for one until the deadline.
  Wait take(Msg& out, Clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    const Wait w = wait_until(cv_, lock, deadline, [&] { return !queue_.empty(); });
    if (w == Wait::ok) {
      out = std::move(queue_.front());
      queue_.pop_front();
    }
    return w;
  }
  // The oldest queued sample without waiting; false if none.
  bool try_take(Msg& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return false;
    out = std::move(queue_.front());
    queue_.pop_front();
    return true;
  }
  // The newest queued sample, dropping older ones (for real-time consumers); false if none.
  bool take_latest(Msg& out, std::size_t& dropped) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return false;
    dropped = queue_.size() - 1;
    out = std::move(queue_.back());
    queue_.clear();
    return true;
  }
  Wait wait_matched(int count, Clock::time_point deadline) {
    return matched_.wait(deadline, [count](int n) { return n >= count; });
  }
  int matched() { return matched_.get(); }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    Msg sample;
    eprosima::fastdds::dds::SampleInfo info;
    bool any = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      while (reader->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) {
          queue_.push_back(sample);
          any = true;
        }
      }
    }
    if (!any) return;
    cv_.notify_all();
    if (on_arrival_) on_arrival_();
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override {
    matched_.set(info.current_count);
  }

 private:
  const std::function<void()> on_arrival_;  // first: set before the reader exists
  eprosima::fastdds::dds::Subscriber* subscriber_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::ContentFilteredTopic* filtered_ = nullptr;  // with the step filter
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Msg> queue_;
  MatchCounter matched_;
};

}  // namespace subtask::dds
