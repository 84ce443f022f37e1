#pragma once
/// Thin RAII and QoS helpers over Cyclone DDS's C API, with ROS 2's naming and defaults.
#include <cstdint>
#include <stdexcept>
#include <string>

#include <dds/dds.h>

namespace rtplan::dds {

/// A DDS call failed during set-up (host side: a message, never a crash).
struct DdsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The domain id: `cli` if >= 0, else ROS_DOMAIN_ID, else 0; must be 0..232 (ROS 2's range).
std::uint32_t resolve_domain(int cli);

/// Reliable, keep-last `depth` (ROS 2's default QoS profile is reliable, volatile, depth 10),
/// transient-local for latched topics such as the reference path.
struct QosSpec {
  int depth = 1;
  bool transient_local = false;
};

/// A participant on one domain; deleting it deletes its topics, readers and writers.
class Participant {
public:
  explicit Participant(std::uint32_t domain);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  [[nodiscard]] dds_entity_t id() const { return id_; }
  /// Topic "rt" + `ros_name` of type `desc` (ROS 2's mapping of topic names).
  dds_entity_t topic(const dds_topic_descriptor_t& desc, const std::string& ros_name);
  dds_entity_t reader(dds_entity_t topic, const QosSpec& qos);
  dds_entity_t writer(dds_entity_t topic, const QosSpec& qos);

private:
  dds_entity_t id_ = 0;
};

/// The latest valid sample of a reader, taken (or read) as a loan; returned on destruction.
template <class Msg>
class Loan {
public:
  /// take = true removes the samples (each is seen once); false leaves the latest in place.
  Loan(dds_entity_t reader, bool take) : reader_(reader) {
    n_ = take ? dds_take(reader, buf_, info_, kMax, kMax) : dds_read(reader, buf_, info_, kMax, kMax);
    for (int i = n_ - 1; i >= 0 && sample_ == nullptr; --i)
      if (info_[i].valid_data) sample_ = static_cast<const Msg*>(buf_[i]);
  }
  ~Loan() {
    if (n_ > 0) dds_return_loan(reader_, buf_, n_);
  }
  Loan(const Loan&) = delete;
  Loan& operator=(const Loan&) = delete;
  /// The newest valid sample, or nullptr.
  [[nodiscard]] const Msg* get() const { return sample_; }
  /// Every sample of the loan, oldest first (a listener that must see each event, not only
  /// the newest: get() alone drops the others taken with it).
  [[nodiscard]] int count() const { return n_; }
  /// Sample i of the loan, or nullptr where it carries no data (a disposal).
  [[nodiscard]] const Msg* at(int i) const { return info_[i].valid_data ? static_cast<const Msg*>(buf_[i]) : nullptr; }

private:
  static constexpr int kMax = 8;
  dds_entity_t reader_;
  void* buf_[kMax] = {};
  dds_sample_info_t info_[kMax]{};
  int n_ = 0;
  const Msg* sample_ = nullptr;
};

/// Number of matched remote readers of `writer` (subscriptions) or writers of `reader`.
std::uint32_t matched_readers(dds_entity_t writer);
std::uint32_t matched_writers(dds_entity_t reader);

}  // namespace rtplan::dds
