// A take returns every sample that waited, oldest first: a listener that prints only the
// newest (Loan::get) loses events, as the probe did in CI's dds.node_faults.
#include <gtest/gtest.h>

#include <cstring>

#include "dds/dds_entities.hpp"
#include "dds/message_buffers.hpp"

namespace rtplan::dds {
namespace {

TEST(Loan, EverySampleOfATakeIsThereOldestFirst) {
  Participant pp(resolve_domain(-1));
  const dds_entity_t topic = pp.topic(rtplan_msgs_msg_dds__Diagnostics__desc, "/rtplan_test/diagnostics");
  const dds_entity_t writer = pp.writer(topic, {8, false});
  const dds_entity_t reader = pp.reader(topic, {8, false});
  DiagnosticsMsg msg{};
  const char* events[] = {"rejected input", "stale ego state", "planned"};
  for (const char* e : events) {
    std::strncpy(msg.message, e, sizeof msg.message - 1);
    std::strncpy(msg.status_name, "Ok", sizeof msg.status_name - 1);
    ASSERT_EQ(dds_write(writer, &msg), DDS_RETCODE_OK);
  }
  const Loan<DiagnosticsMsg> got(reader, true);
  ASSERT_EQ(got.count(), 3);
  for (int i = 0; i < 3; ++i) {
    ASSERT_NE(got.at(i), nullptr);
    EXPECT_STREQ(got.at(i)->message, events[i]);
  }
  EXPECT_STREQ(got.get()->message, "planned");  // get(): the newest only
}

}  // namespace
}  // namespace rtplan::dds
