// Haptic walking in treadmill orientation (§5: the maximal-projection plane is the floor,
// gravity along the gaze). Oracles: orthonormality, the drawing's own orientation transform,
// and the spring law of a barrier: a probe pressed d into the floor feels k·d straight up.
#include <spacewalk/core/error.hpp>
#include <spacewalk/haptics/device.hpp>
#include <spacewalk/haptics/force.hpp>
#include <spacewalk/haptics/servo.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/render/view.hpp>

#include <gtest/gtest.h>

namespace {

using sw::Mat3;
using sw::Vec2;
using sw::Vec3;
using sw::haptics::Constraint;
using sw::haptics::ForceModel;
using sw::haptics::ForceOptions;
using sw::haptics::LoopOptions;
using sw::haptics::ManualProbe;
using sw::haptics::Mode;
using sw::haptics::ServoLoop;
using sw::render::Orientation;

TEST(HapticTreadmill, DeviceToViewIsARotation) {
  for (Orientation o : {Orientation::kScreen, Orientation::kTreadmill}) {
    const Mat3 m = sw::render::device_to_view(o);
    EXPECT_TRUE((m.transpose() * m).isApprox(Mat3::Identity(), 1e-15));
    EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
  }
  EXPECT_TRUE(sw::render::device_to_view(Orientation::kScreen).isApprox(Mat3::Identity()));
  // Treadmill: device down is the gaze z (into the floor), device forward (away from the
  // user) is the walker's +y, device right stays x.
  const Mat3 t = sw::render::device_to_view(Orientation::kTreadmill);
  EXPECT_TRUE((t * Vec3(0, -1, 0)).isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE((t * Vec3(0, 0, 1)).isApprox(Vec3(0, 1, 0)));
  EXPECT_TRUE((t * Vec3(1, 0, 0)).isApprox(Vec3(1, 0, 0)));
}

TEST(HapticTreadmill, ProbeIsDrawnWhereTheDeviceIs) {
  // The drawing's orientation (pitch 0) brings a device direction back to the same direction
  // in the GL world (x right, y up, z towards the user), in both orientations.
  const Mat3 device_in_gl = Vec3(1, 1, -1).asDiagonal();
  for (Orientation o : {Orientation::kScreen, Orientation::kTreadmill}) {
    sw::render::ViewOptions v;
    v.orientation = o;
    v.treadmill_pitch_deg = 0;
    const sw::render::Camera cam = sw::render::make_camera(v, 1.0, 1.0);
    const Mat3 world = cam.view.topLeftCorner<3, 3>() * sw::render::device_to_view(o);
    EXPECT_TRUE(world.isApprox(device_in_gl, 1e-12)) << world;
  }
}

TEST(HapticTreadmill, PressingDownIntoTheFloorFeelsKDUp) {
  sw::SimplicialComplex mesh = sw::open_mesh("plane:size=4,res=40x40");
  sw::walk::WalkMesh wm(mesh);
  ForceOptions fo;
  fo.constraint = Constraint::kBarrier;
  fo.mode = Mode::kStatic;
  fo.stiffness = 500;
  fo.damping = 0;
  fo.max_force = 1e6;
  fo.radius = 0.6;
  ForceModel model(wm, {1640, {0.2, 0.3, 0.5}}, Vec2(1, 0), fo);  // the plane's middle
  ManualProbe dev;
  LoopOptions lo;
  lo.device_to_view = sw::render::device_to_view(Orientation::kTreadmill);
  ServoLoop loop(model, dev, lo);
  for (double d : {0.001, 0.004, 0.01}) {
    // Over the floor at (right 0.1, forward 0.2), pressed down by d.
    dev.set_position(Vec3(0.1, -d, 0.2));
    loop.run_unpaced(2);
    const Vec3 f = dev.force();  // device coordinates
    EXPECT_NEAR(f.norm(), fo.stiffness * d, 1e-9 * fo.stiffness) << "d = " << d;
    EXPECT_TRUE(f.normalized().isApprox(Vec3(0, 1, 0), 1e-9)) << f.transpose();
    // The force model itself stays in the walker's frame: pushed out along −gaze.
    const auto& c = model.last();
    EXPECT_TRUE(c.probe.isApprox(Vec3(0.1, 0.2, d), 1e-12)) << c.probe.transpose();
    EXPECT_TRUE(c.force.isApprox(Vec3(0, 0, -fo.stiffness * d), 1e-9)) << c.force.transpose();
  }
  dev.set_position(Vec3(0.1, 0.01, 0.2));  // above the floor: a barrier is not felt
  loop.run_unpaced(2);
  EXPECT_EQ(dev.force().norm(), 0.0);
}

TEST(HapticTreadmill, ReflectionIsRejected) {
  LoopOptions lo;
  lo.device_to_view = Vec3(1, 1, -1).asDiagonal();
  EXPECT_THROW(sw::haptics::validate(lo), sw::ArgumentError);
}

}  // namespace
