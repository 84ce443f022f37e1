#include "dds/dds_entities.hpp"

#include <cstdlib>

namespace rtplan::dds {
namespace {

dds_entity_t check(dds_entity_t e, const std::string& what) {
  if (e < 0) throw DdsError(what + ": " + dds_strretcode(e));
  return e;
}

/// Owns a dds_qos_t for one call.
struct Qos {
  explicit Qos(const QosSpec& spec) : q(dds_create_qos()) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, spec.depth);
    dds_qset_durability(q, spec.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  }
  ~Qos() { dds_delete_qos(q); }
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* q;
};

}  // namespace

std::uint32_t resolve_domain(int cli) {
  long d = cli;
  if (cli < 0) {
    const char* env = std::getenv("ROS_DOMAIN_ID");
    d = 0;
    if (env != nullptr && *env != '\0') {
      char* end = nullptr;
      d = std::strtol(env, &end, 10);
      if (end == env || *end != '\0') throw DdsError(std::string("ROS_DOMAIN_ID is not a number: '") + env + "'");
    }
  }
  if (d < 0 || d > 232) throw DdsError("the DDS domain id must be in 0..232 (ROS 2's range), got " + std::to_string(d));
  return static_cast<std::uint32_t>(d);
}

Participant::Participant(std::uint32_t domain)
    : id_(check(dds_create_participant(domain, nullptr, nullptr),
                "creating the DDS participant on domain " + std::to_string(domain) + " (check CYCLONEDDS_URI)")) {}

Participant::~Participant() { dds_delete(id_); }

dds_entity_t Participant::topic(const dds_topic_descriptor_t& desc, const std::string& ros_name) {
  if (ros_name.empty() || ros_name[0] != '/') throw DdsError("a ROS topic name starts with '/': '" + ros_name + "'");
  return check(dds_create_topic(id_, &desc, ("rt" + ros_name).c_str(), nullptr, nullptr), "creating topic " + ros_name);
}

dds_entity_t Participant::reader(dds_entity_t topic, const QosSpec& spec) {
  const Qos qos(spec);
  return check(dds_create_reader(id_, topic, qos.q, nullptr), "creating a reader");
}

dds_entity_t Participant::writer(dds_entity_t topic, const QosSpec& spec) {
  const Qos qos(spec);
  return check(dds_create_writer(id_, topic, qos.q, nullptr), "creating a writer");
}

std::uint32_t matched_readers(dds_entity_t writer) {
  dds_publication_matched_status_t st{};
  return dds_get_publication_matched_status(writer, &st) == DDS_RETCODE_OK ? st.current_count : 0;
}

std::uint32_t matched_writers(dds_entity_t reader) {
  dds_subscription_matched_status_t st{};
  return dds_get_subscription_matched_status(reader, &st) == DDS_RETCODE_OK ? st.current_count : 0;
}

}  // namespace rtplan::dds
