// An independent DDS peer: Fast DDS (what ROS 2 uses by default) with the types that
// `fastddsgen -typeros2` generates from host/dds/idl. Subscribes to rt/planning/trajectory
// as a ROS 2 node would and prints every sample in rtplan_dds_probe's line format.
// Usage: rtplan_fastdds_peer DOMAIN SECONDS   (UDP on 127.0.0.1 only)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "autoware_planning_msgsPubSubTypes.h"

using namespace eprosima::fastdds::dds;

namespace {

void print(const autoware_planning_msgs::msg::Trajectory& t) {
  std::printf("trajectory %d.%09u %zu", t.header().stamp().sec(), t.header().stamp().nanosec(), t.points().size());
  for (const auto& p : t.points())
    std::printf(" %.17g %.17g %.17g %.17g %.9g %.9g %.9g", p.pose().position().x(), p.pose().position().y(),
                p.pose().orientation().z(), p.pose().orientation().w(), static_cast<double>(p.longitudinal_velocity_mps()),
                static_cast<double>(p.acceleration_mps2()), static_cast<double>(p.front_wheel_angle_rad()));
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return 2;
  const int domain = std::atoi(argv[1]);
  const double seconds = std::atof(argv[2]);
  DomainParticipantQos pqos;
  pqos.name("rtplan_fastdds_peer");
  // Loopback only: UDPv4 on 127.0.0.1, unicast discovery to the ports of participant ids
  // 0..30 (the RTPS port mapping Cyclone uses with its loopback configuration).
  pqos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  pqos.transport().user_transports.push_back(udp);
  for (int pid = 0; pid <= 30; ++pid) {
    eprosima::fastrtps::rtps::Locator_t peer;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
    peer.port = static_cast<std::uint32_t>(7400 + 250 * domain + 10 + 2 * pid);
    pqos.wire_protocol().builtin.initialPeersList.push_back(peer);
  }
  pqos.wire_protocol().builtin.metatrafficMulticastLocatorList.clear();
  DomainParticipant* participant = DomainParticipantFactory::get_instance()->create_participant(domain, pqos);
  if (participant == nullptr) {
    std::fprintf(stderr, "rtplan_fastdds_peer: no participant\n");
    return 1;
  }
  TypeSupport type(new autoware_planning_msgs::msg::TrajectoryPubSubType());
  type.register_type(participant);
  std::fprintf(stderr, "rtplan_fastdds_peer: type %s\n", type.get_type_name().c_str());
  Topic* topic = participant->create_topic("rt/planning/trajectory", type.get_type_name(), TOPIC_QOS_DEFAULT);
  Subscriber* sub = participant->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  DataReaderQos rqos = DATAREADER_QOS_DEFAULT;
  rqos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  rqos.history().kind = KEEP_LAST_HISTORY_QOS;
  rqos.history().depth = 64;
  DataReader* reader = sub->create_datareader(topic, rqos);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int received = 0;
  while (std::chrono::steady_clock::now() < until) {
    autoware_planning_msgs::msg::Trajectory t;
    SampleInfo info;
    while (reader->take_next_sample(&t, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) {
        print(t);
        ++received;
      }
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::fprintf(stderr, "rtplan_fastdds_peer: %d trajectories\n", received);
  participant->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant);
  return 0;
}
