// The overlay panel: one line per trial on time relative to its alignment event (t = 0), coloured
// by condition; the legend lists the conditions with their colours and trial counts.
#include <fmt/format.h>
#include <imgui.h>

#include "console/app/overlay_actions.hpp"
#include "console/app/panels.hpp"

namespace s2d::console {

void draw_overlay(PanelContext& c, const PanelSpec& p, float h) {
  if (!c.s.overlay) {
    ImGui::TextDisabled("%s: no overlay (script: overlay channel=imu_pitch_deg align=arrival by=cadence)",
                        p.id.c_str());
    return;
  }
  const Overlay& o = *c.s.overlay;
  const std::string title =
      p.title.empty() ? fmt::format("{} aligned on '{}' (t = 0), by {}", o.channel, o.align, o.color_by) : p.title;
  plot::PlotSpec sp;
  sp.id = p.id.c_str();
  sp.title = title.c_str();
  sp.height_px = h;
  sp.x = {o.view_min, o.view_max};
  if (!o.y_auto) {
    sp.y_auto = false;
    sp.y = {o.y_min, o.y_max};
  }
  sp.cursor_t = 0.0;  // the alignment event; the legend reads each trial's value there
  if (ImGui::SmallButton("reset view")) c.actions.push_back([](AppState& st) { overlay_reset_view(st); });
  ImGui::SameLine();
  ImGui::TextDisabled("drag: pan  wheel: zoom  right-drag: box  double-click: reset");
  sp.height_px = h - ImGui::GetFrameHeightWithSpacing();
  if (!plot::BeginPlot(sp)) return;
  for (const auto& t : o.traces) {
    const std::string label = fmt::format("trial {} ({})", t.trial_id, t.condition);
    plot::PlotLine(label.c_str(), t.t_s, t.value, plot::palette(t.group));
  }
  for (std::size_t g = 0; g < o.conditions.size(); ++g) {
    std::size_t n = 0;
    for (const auto& t : o.traces) n += t.group == static_cast<int>(g);
    plot::PlotNote(fmt::format("{}: {} trials", o.conditions[g], n), plot::palette(static_cast<int>(g)));
  }
  const plot::PlotInput in = plot::EndPlot();
  c.s.report.plots[p.id] = in.transform;
  // The same gestures as the time plots, on the overlay's own view (cursor clicks do not apply:
  // cursor A stays on the alignment event).
  if (in.fit) {
    c.actions.push_back([](AppState& st) { overlay_reset_view(st); });
    return;
  }
  if (in.pan_dt != 0) c.actions.push_back([dt = in.pan_dt](AppState& st) { overlay_pan(st, dt); });
  if (in.zoom_factor != 1)
    c.actions.push_back([t = in.zoom_about_t, f = in.zoom_factor](AppState& st) { overlay_zoom_about(st, t, f); });
  if (in.box_x && in.box_x->span() > 1e-4)
    c.actions.push_back([b = *in.box_x](AppState& st) { overlay_zoom(st, b.min, b.max); });
  if (in.box_y && in.box_y->span() > 0)
    c.actions.push_back([b = *in.box_y](AppState& st) { overlay_zoom_y(st, b.min, b.max); });
}

}  // namespace s2d::console
