// The sweep id and the journal checksums: FNV-1a 64 as published, so they stay the same on every
// machine and in every version.
#include "core/common/Fingerprint.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

TEST(Fingerprint, IsFnv1a64InHex) {
    // The reference values of the FNV test suite (www.isthe.com/chongo/tech/comp/fnv).
    EXPECT_EQ(fingerprintHex(""), "cbf29ce484222325");
    EXPECT_EQ(fingerprintHex("a"), "af63dc4c8601ec8c");
    EXPECT_EQ(fingerprintHex("foobar"), "85944171f73967e8");
    EXPECT_NE(fingerprintHex("17,3,1:242:3:13"), fingerprintHex("17,3,1:243:3:13"));
}

}  // namespace
}  // namespace qnav
