// The layout check every PointCloud2 reader runs first, on a stand-in of the message
// (the core is ROS-free; the template reads the same members).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "wildos_core/sensors/cloud_layout.h"

namespace {

struct Field {
  std::string name;
  uint32_t offset = 0;
  uint8_t datatype = wildos::kCloudFloat32;
  uint32_t count = 1;
};

struct Cloud {
  uint32_t height = 1, width = 0;
  std::vector<Field> fields;
  bool is_bigendian = false;
  uint32_t point_step = 0, row_step = 0;
  std::vector<uint8_t> data;
};

// `n` points of x, y, z, label (16 bytes), one row.
Cloud cloud(uint32_t n) {
  Cloud c;
  c.width = n;
  c.fields = {{"x", 0}, {"y", 4}, {"z", 8}, {"label", 12}};
  c.point_step = 16;
  c.row_step = 16 * n;
  c.data.resize(c.row_step);
  return c;
}

const std::vector<std::string> kXyz{"x", "y", "z"};

}  // namespace

TEST(CloudLayout, AcceptsAWellFormedCloudAndAnEmptyOne) {
  EXPECT_EQ(wildos::cloudLayoutProblem(cloud(5), kXyz), "");
  EXPECT_EQ(wildos::cloudLayoutProblem(cloud(5), {"x", "y", "z", "label"}), "");
  EXPECT_EQ(wildos::cloudLayoutProblem(cloud(0), kXyz), "");
  Cloud padded = cloud(3);  // rows longer than their points, two rows
  padded.height = 2;
  padded.row_step = 64;
  padded.data.resize(128);
  EXPECT_EQ(wildos::cloudLayoutProblem(padded, kXyz), "");
  ASSERT_NE(wildos::cloudField(padded, "label"), nullptr);
  EXPECT_EQ(wildos::cloudField(padded, "label")->offset, 12u);
  EXPECT_EQ(wildos::cloudField(padded, "rgb"), nullptr);
}

TEST(CloudLayout, RefusesTruncatedDataAndStepsTooSmall) {
  Cloud c = cloud(4);
  c.data.resize(63);  // one byte short
  EXPECT_NE(wildos::cloudLayoutProblem(c, kXyz).find("data size"), std::string::npos);
  c = cloud(4);
  c.height = 2;  // declares a second row the data does not hold
  EXPECT_NE(wildos::cloudLayoutProblem(c, kXyz), "");
  c = cloud(4);
  c.row_step = 48;  // shorter than its points
  EXPECT_NE(wildos::cloudLayoutProblem(c, kXyz), "");
  c = cloud(4);
  c.width = 0x40000000u;  // point_step * width wraps round in 32 bits
  c.row_step = 0;
  EXPECT_NE(wildos::cloudLayoutProblem(c, kXyz), "");
  c = cloud(2);
  c.height = 0x80000000u;  // row_step * height wraps round in 32 bits
  EXPECT_NE(wildos::cloudLayoutProblem(c, kXyz), "");
}

TEST(CloudLayout, RefusesFieldsMissingOfAnotherTypeOrBeyondThePoint) {
  Cloud c = cloud(2);
  c.fields.erase(c.fields.begin() + 2);
  const std::string why = wildos::cloudLayoutProblem(c, kXyz);
  EXPECT_NE(why.find("x, y and z"), std::string::npos) << why;
  c = cloud(2);
  c.fields[1].datatype = 8;  // FLOAT64
  EXPECT_NE(wildos::cloudLayoutProblem(c, kXyz), "");
  c = cloud(2);
  c.fields[3].offset = 14;  // label ends 2 bytes beyond the point
  EXPECT_EQ(wildos::cloudLayoutProblem(c, kXyz), "");
  EXPECT_NE(wildos::cloudLayoutProblem(c, {"x", "y", "z", "label"}).find("label"), std::string::npos);
  c = cloud(2);
  c.fields[0].offset = 0xFFFFFFFEu;  // offset + 4 wraps round in 32 bits
  EXPECT_NE(wildos::cloudLayoutProblem(c, kXyz), "");
  c = cloud(2);
  c.is_bigendian = true;
  EXPECT_NE(wildos::cloudLayoutProblem(c, kXyz).find("big-endian"), std::string::npos);
}
