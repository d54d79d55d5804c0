// The overlay's own view: pan, wheel zoom about the mouse, box zoom, and reset to the range it
// opened with, as plain actions (the same the panel's mouse gestures call).
#include <gtest/gtest.h>

#include "console/app/overlay_actions.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

AppState with_overlay() {
  AppState s;
  Overlay o;
  o.channel = "imu_pitch_deg";
  o.view_min = o.home_min = -6;
  o.view_max = o.home_max = 4;
  s.overlay = o;
  return s;
}

TEST(OverlayView, PansZoomsAndResets) {
  AppState s = with_overlay();
  overlay_pan(s, 2);
  EXPECT_DOUBLE_EQ(s.overlay->view_min, -4);
  EXPECT_DOUBLE_EQ(s.overlay->view_max, 6);
  overlay_zoom_about(s, 0, 0.5);  // t = 0 stays where it is
  EXPECT_DOUBLE_EQ(s.overlay->view_min, -2);
  EXPECT_DOUBLE_EQ(s.overlay->view_max, 3);
  overlay_zoom(s, -1, 1);
  overlay_zoom_y(s, -30, 15);
  EXPECT_FALSE(s.overlay->y_auto);
  EXPECT_DOUBLE_EQ(s.overlay->view_min, -1);
  overlay_reset_view(s);
  EXPECT_DOUBLE_EQ(s.overlay->view_min, -6);
  EXPECT_DOUBLE_EQ(s.overlay->view_max, 4);
  EXPECT_TRUE(s.overlay->y_auto);
  EXPECT_EQ(s.view.min, 0);  // the trial's linked view is not touched
}

TEST(OverlayView, RefusesWithoutAnOverlayOrABadRange) {
  AppState none;
  EXPECT_THROW(overlay_pan(none, 1), ConfigError);
  AppState s = with_overlay();
  EXPECT_THROW(overlay_zoom(s, 2, 1), ConfigError);
  EXPECT_THROW(overlay_zoom_y(s, 1, 1), ConfigError);
}

}  // namespace
}  // namespace s2d::console
