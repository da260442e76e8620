// orient_sensor.hpp: the firmware-side encoder writes exactly what the generic codec writes for the descriptor.
#include <qorient/hid/orient_sensor.hpp>
#include <qorient/hid/report.hpp>

#include "hid_test_util.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace qorient::hid;

TEST(OrientSensor, SimProfileUsesTheseBytes) {
  EXPECT_EQ(orient_sensor::descriptor_size, 47u);
  EXPECT_EQ(qorient_test::profile_bytes("orient-sensor"),
            std::vector<std::uint8_t>(orient_sensor::descriptor,
                                      orient_sensor::descriptor + orient_sensor::descriptor_size));
}

TEST(OrientSensor, EncodeReportMatchesTheCodec) {
  auto p = qorient_test::parse_bytes(qorient_test::profile_bytes("orient-sensor"));
  ASSERT_TRUE(p.result.ok());
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int32_t> any(INT32_MIN, INT32_MAX);
  for (int trial = 0; trial < 1000; ++trial) {
    std::int32_t q[4];
    for (auto& c : q) c = trial == 0 ? orient_sensor::one : any(rng);
    const auto seq = static_cast<std::uint8_t>(trial);
    std::uint8_t mine[orient_sensor::report_size];
    orient_sensor::encode_report(seq, q, mine);
    std::vector<std::int64_t> v = {seq, q[0], q[1], q[2], q[3]};
    std::uint8_t theirs[32];
    const codec_result r = encode(p.d(), report_type::input, 1, v.data(), v.size(), theirs, sizeof theirs);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.size, orient_sensor::report_size);
    ASSERT_EQ(std::vector<std::uint8_t>(mine, mine + r.size), std::vector<std::uint8_t>(theirs, theirs + r.size));
    std::uint8_t s = 0;
    std::int32_t back[4] = {};
    ASSERT_TRUE(orient_sensor::decode_report(mine, sizeof mine, s, back));
    EXPECT_EQ(s, seq);
    for (int k = 0; k < 4; ++k) {
      const std::int32_t want = q[k] > orient_sensor::one ? orient_sensor::one
                                : q[k] < -orient_sensor::one ? -orient_sensor::one : q[k];
      EXPECT_EQ(back[k], want);
    }
  }
}

TEST(OrientSensor, DecodeRejectsOtherReports) {
  std::uint8_t r[orient_sensor::report_size] = {};
  std::uint8_t s = 9;
  std::int32_t q[4] = {5, 5, 5, 5};
  EXPECT_FALSE(orient_sensor::decode_report(r, sizeof r, s, q));  // ID 0
  r[0] = 1;
  EXPECT_FALSE(orient_sensor::decode_report(r, sizeof r - 1, s, q));
  EXPECT_FALSE(orient_sensor::decode_report(nullptr, sizeof r, s, q));
  EXPECT_EQ(s, 9);
  EXPECT_EQ(q[0], 5);
  EXPECT_TRUE(orient_sensor::decode_report(r, sizeof r, s, q));
  EXPECT_EQ(q[0], 0);
}

}  // namespace
