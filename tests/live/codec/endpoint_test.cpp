#include "live/endpoint.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vsss::live {
namespace {

TEST(live_endpoint, ParsesAddressesAndRefusesNonsenseClearly) {
  const Endpoint e = parse_endpoint("224.0.0.1:10002", "--vision");
  EXPECT_EQ(e.port, 10002);
  EXPECT_TRUE(e.multicast());
  EXPECT_EQ(e.to_string(), "224.0.0.1:10002");
  EXPECT_FALSE(parse_endpoint("127.0.0.1:20011", "--output").multicast());
  EXPECT_EQ(parse_endpoint("localhost:20011", "--output").to_string(), "127.0.0.1:20011");
  for (const char* bad : {"224.0.0.1", "224.0.0.1:0", "224.0.0.1:70000", "224.0.0.1:12x",
                          "no.such.host.invalid:1", ":5"}) {
    try {
      parse_endpoint(bad, "--vision");
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& err) {
      EXPECT_NE(std::string(err.what()).find("--vision"), std::string::npos) << err.what();
    }
  }
}

}  // namespace
}  // namespace vsss::live
