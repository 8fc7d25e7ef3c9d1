// Depth frames and what a depth source returns: the images' sizes checked against each other and the intrinsics.
#include <gtest/gtest.h>

#include <string>

#include "sartor/geom/error.hpp"
#include "sartor/scan/depth_frame.hpp"
#include "sartor/scan/depth_source.hpp"

using namespace sartor;
using namespace sartor::scan;

namespace {

CameraIntrinsics vga() {
  CameraIntrinsics c;
  c.width = 640, c.height = 480, c.fx = c.fy = 570.3, c.cx = 319.5, c.cy = 239.5;
  return c;
}

}  // namespace

TEST(DepthFrame, CheckFrameNamesTheMismatch) {
  DepthFrame frame;
  frame.intrinsics = vga();
  frame.depth = DepthImage::filled(640, 480);
  EXPECT_NO_THROW(checkFrame(frame, "frame 0"));
  frame.colour = ColourImage::filled(320, 240);
  try {
    checkFrame(frame, "frame 0");
    FAIL() << "a registered colour image of another size was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("frame 0"), std::string::npos) << e.what();
  }
  frame.colour = {};
  frame.depth.data.pop_back();
  EXPECT_THROW(checkFrame(frame, "frame 0"), InvalidInput);
}

TEST(DepthFrame, ImagesAreRowMajor) {
  DepthImage depth = DepthImage::filled(4, 3);
  depth.at(1, 2) = 7;
  EXPECT_EQ(depth.data[2 * 4 + 1], 7);
  ColourImage colour = ColourImage::filled(4, 3);
  colour.at(3, 1, 2) = 9;
  EXPECT_EQ(colour.data[(1 * 4 + 3) * 3 + 2], 9);
  EXPECT_EQ(nReturns(depth), 1u);
}

TEST(FrameRead, SaysWhetherItHoldsAFrame) {
  DepthFrame frame;
  frame.index = 4;
  const FrameRead read = FrameRead::of(std::move(frame));
  EXPECT_TRUE(read.hasFrame());
  EXPECT_EQ(read.frame->index, 4);
  EXPECT_FALSE(FrameRead::timeout().hasFrame());
  EXPECT_EQ(FrameRead::end().status, FrameRead::Status::End);
  EXPECT_FALSE(FrameRead::end().frame);
}
