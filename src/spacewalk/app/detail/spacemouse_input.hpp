#pragma once
/// \file spacemouse_input.hpp
/// The viewer's 3D mouse (§5: "ideally adapted to 4D orientation control using
/// three-degree-of-freedom control devices"), read through libspnav once per frame:
/// translation walks (x, y on screen; x, y, z inside a 3-manifold), rotation drives the 4D
/// orientation (x–w, y–w, z–w planes; the 3D inset's rolling ball for N = 3), button 0
/// toggles walk / push, button 1 resets. Without spacenavd the viewer says so once and goes on.
#include <spacewalk/app/session.hpp>
#include <spacewalk/haptics/spacemouse.hpp>

#include <functional>
#include <memory>
#include <string>

namespace sw::app {

/// Radians per second of a full 3D-mouse rotation deflection.
inline constexpr double kSpaceMouseTurnRate = 1.5;

/// Apply one frame of a held 3D-mouse deflection to a session: walk by translation ·
/// speed · dt (object radii per second × radius), turn 4D planes by rotation · rate · dt.
/// \param radius  the object radius (walking speed scale)
void apply_spacemouse(Session& s, const haptics::SpaceMouseCommand& state, double dt,
                      double radius);

class SpaceMouseInput {
 public:
  /// Connect (once); `say` gets the one-line reason when there is no daemon.
  void open(const std::function<void(const std::string&)>& say);
  bool connected() const { return mouse_ != nullptr; }
  const std::string& status() const { return status_; }
  /// Read the pending events: buttons act at once; the held deflection is returned.
  /// \return the latest motion state (zero when not connected)
  haptics::SpaceMouseCommand poll(Session& s);

 private:
  std::unique_ptr<haptics::SpaceMouse> mouse_;
  bool tried_ = false;
  std::string status_ = "3D mouse: not opened";
};

}  // namespace sw::app
