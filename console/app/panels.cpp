// The time-series panels of a trial: every one shares the x range and the cursors of the state and
// shows the trial's events as markers.
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "console/app/actions.hpp"
#include "console/app/label_actions.hpp"
#include "console/app/panels.hpp"
#include "console/plot/readout.hpp"

namespace s2d::console {

using plot::rgb;

namespace {

// the arrival / criterion threshold colours (the screenshot test looks for these exact values)
constexpr plot::Color kNoseDownColor = rgb(255, 60, 60);
constexpr plot::Color kPitchDeepColor = rgb(255, 160, 0);
constexpr plot::Color kMarginColor = rgb(200, 120, 255);
constexpr plot::Color kContactColor = rgb(255, 255, 255);
constexpr plot::Color kDwellShade = rgb(90, 200, 90, 45);
// The detected tape line over the ROI image (pure green: distinct from the image's grey floor and dark tape).
constexpr ImU32 kRoiLineColor = IM_COL32(0, 255, 0, 255);

// Applies what the user did to a plot as actions (the same functions a script calls).
void apply(AppState& s, const std::string& panel, const plot::PlotInput& in) {
  if (in.fit) {
    fit(s);
    return;
  }
  if (in.pan_dt != 0) pan(s, in.pan_dt);
  if (in.zoom_factor != 1) zoom_about(s, in.zoom_about_t, in.zoom_factor);
  if (in.set_cursor_t) set_cursor(s, *in.set_cursor_t);
  if (in.set_cursor2_t) set_cursor2(s, *in.set_cursor2_t);
  if (in.box_x && in.box_x->span() > 1e-4) zoom(s, in.box_x->min, in.box_x->max);
  if (in.box_y && in.box_y->span() > 0) set_panel_y(s, panel, in.box_y->min, in.box_y->max);
  if (in.annotate_x) begin_annotation(s, in.annotate_x->min, in.annotate_x->max);
}

plot::PlotSpec spec_for(const PanelContext& c, const PanelSpec& p, const char* title, float height) {
  plot::PlotSpec sp;
  sp.id = p.id.c_str();
  sp.title = p.title.empty() ? title : p.title.c_str();
  sp.height_px = height;
  sp.x = c.s.view;
  const auto it = c.s.panels.find(p.id);
  if (it != c.s.panels.end() && !it->second.y_auto) {
    sp.y_auto = false;
    sp.y = it->second.y;
  }
  sp.cursor_t = c.s.cursor_t;
  sp.cursor2_t = c.s.cursor2_t;
  return sp;
}

void finish(PanelContext& c, const PanelSpec& p) {
  plot::PlotEvents(c.events);
  plot::PlotBands(c.bands);
  const plot::PlotInput in = plot::EndPlot();
  c.s.report.plots[p.id] = in.transform;
  c.actions.push_back([in, id = p.id](AppState& s) { apply(s, id, in); });
}

std::span<const double> tel_t(const TrialData& d) { return d.telemetry.time(); }
std::span<const float> tel(const TrialData& d, const char* name) { return d.telemetry.real(name); }
const plot::MinMaxIndex* idx(const TrialData& d, const char* name) { return d.telemetry.index(name); }
// a telemetry channel as a line, with its min/max index once it has one
void tel_line(const TrialData& d, const char* label, const char* name, plot::Color c, plot::ValueMap map = {},
              float thickness = 2.0f) {
  plot::PlotLine(label, tel_t(d), tel(d, name), c, map, thickness, idx(d, name));
}

void draw_states(PanelContext& c, const PanelSpec& p, float h) {
  plot::PlotSpec sp = spec_for(c, p, "States", h);
  sp.lanes = true;
  if (!plot::BeginPlot(sp)) return;
  const TrialData& d = *c.data;
  const auto t = tel_t(d);
  const auto upper = d.telemetry.integer("upper_state");
  const auto sub = d.telemetry.integer("sub_state");
  static const std::vector<plot::Color> upper_colors{rgb(80, 160, 255), rgb(255, 200, 60), rgb(255, 140, 40),
                                                     rgb(230, 80, 200), rgb(60, 210, 200), rgb(90, 200, 90),
                                                     rgb(200, 200, 200)};
  plot::PlotDigital("upper state", plot::state_runs(t, upper, c.s.view), 0, 2, upper_state_names(), upper_colors);
  // the sub-state lane shows the stair or corridor phase; elsewhere it is empty (-1)
  const auto [i0, i1] = plot::visible_indices(t, c.s.view);
  const std::size_t a = i0 > 0 ? i0 - 1 : 0, b = std::min(t.size(), i1 + 1);
  std::vector<std::int16_t> lane(b > a ? b - a : 0);
  for (std::size_t i = a; i < b; ++i) {
    const auto u = static_cast<UpperState>(upper[i]);
    lane[i - a] = u == UpperState::STAIR_TRAVERSAL   ? sub[i]
                  : u == UpperState::NARROW_CORRIDOR ? static_cast<std::int16_t>(100 + sub[i])
                                                     : static_cast<std::int16_t>(-1);
  }
  static const std::vector<std::string> sub_names = [] {
    std::vector<std::string> n(120);
    for (std::size_t i = 0; i < stair_phase_names().size(); ++i) n[i] = stair_phase_names()[i];
    for (std::size_t i = 0; i < corridor_phase_names().size(); ++i) n[100 + i] = corridor_phase_names()[i];
    return n;
  }();
  static const std::vector<plot::Color> sub_colors = [] {
    std::vector<plot::Color> col(120, rgb(120, 120, 120));
    for (int i = 0; i < 8; ++i) col[static_cast<std::size_t>(i)] = col[static_cast<std::size_t>(100 + i)] = plot::palette(i);
    return col;
  }();
  plot::PlotDigital("stair/corridor", plot::state_runs(t.subspan(a, lane.size()), lane, c.s.view), 1, 2, sub_names,
                    sub_colors);
  finish(c, p);
}

void draw_pitch(PanelContext& c, const PanelSpec& p, float h) {
  if (!plot::BeginPlot(spec_for(c, p, "IMU pitch, deg (+ nose down)", h))) return;
  const TrialData& d = *c.data;
  const TrialContext& k = d.context;
  tel_line(d, "pitch", "imu_pitch_deg", plot::palette(0));
  tel_line(d, "min + margin", "stair_min_pitch_deg", kMarginColor, plot::ValueMap{1.0, k.recovery_margin_deg}, 1.0f);
  plot::DragLineY("pitch_deep", k.pitch_deep_deg, kPitchDeepColor, fmt::format("PITCH_DEEP {:g}", k.pitch_deep_deg).c_str());
  plot::DragLineY("nose_down", k.nose_down_deg, kNoseDownColor, fmt::format("nose-down +{:g}", k.nose_down_deg).c_str());
  finish(c, p);
}

void draw_feet(PanelContext& c, const PanelSpec& p, float h) {
  if (!plot::BeginPlot(spec_for(c, p, "Foot force (sensor units)", h))) return;
  const TrialData& d = *c.data;
  if (d.dwell_ready.load(std::memory_order_acquire)) {
    plot::PlotShaded("all four down", d.four_foot, kDwellShade);
    double longest = 0;
    for (const auto& i : d.four_foot) longest = std::max(longest, i.t1_s - i.t0_s);
    plot::PlotNote(fmt::format("all four > {:g}: longest {:.2f} s (criterion {:g} s)", d.context.contact_threshold,
                               longest, d.context.dwell_s),
                   rgb(90, 200, 90));
  }
  for (int f = 0; f < 4; ++f)
    tel_line(d, kFootNames[static_cast<std::size_t>(f)],
             fmt::format("foot_force_{}", kFootNames[static_cast<std::size_t>(f)]).c_str(), plot::palette(f + 1), {},
             1.0f);
  plot::DragLineY("contact", d.context.contact_threshold, kContactColor,
                  fmt::format("contact {:g}", d.context.contact_threshold).c_str());
  finish(c, p);
}

void draw_ranges(PanelContext& c, const PanelSpec& p, float h) {
  if (!plot::BeginPlot(spec_for(c, p, "Ranges, m", h))) return;
  const TrialData& d = *c.data;
  tel_line(d, "front", "range_front_m", plot::palette(0));
  tel_line(d, "left", "range_left_m", plot::palette(1));
  tel_line(d, "right", "range_right_m", plot::palette(2));
  plot::DragLineY("corridor_threshold", d.context.corridor_threshold_m, rgb(255, 160, 0),
                  fmt::format("corridor < {:g}", d.context.corridor_threshold_m).c_str());
  if (d.context.corridor_half_width_m)
    plot::DragLineY("wall_centred", *d.context.corridor_half_width_m, rgb(255, 255, 255),
                    fmt::format("wall when centred {:.3f}", *d.context.corridor_half_width_m).c_str());
  finish(c, p);
}

void draw_velocity(PanelContext& c, const PanelSpec& p, float h) {
  if (!plot::BeginPlot(spec_for(c, p, "Velocity: commanded vs measured", h))) return;
  const TrialData& d = *c.data;
  tel_line(d, "cmd vx m/s", "cmd_vx_mps", plot::palette(0));
  if (d.truth.ready() > 0)
    plot::PlotLine("true vx m/s", d.truth.time(), d.truth.real("vx_mps"), plot::palette(1), {}, 1.0f,
                   d.truth.index("vx_mps"));
  tel_line(d, "cmd vyaw rad/s", "cmd_vyaw_rps", plot::palette(2));
  tel_line(d, "gyro z rad/s", "gyro_z_rps", plot::palette(3), {}, 1.0f);
  finish(c, p);
}

void draw_loop(PanelContext& c, const PanelSpec& p, float h) {
  if (!plot::BeginPlot(spec_for(c, p, "Loop period, ms", h))) return;
  const TrialData& d = *c.data;
  tel_line(d, "period ms", "loop_period_s", plot::palette(6), plot::ValueMap{1000.0, 0.0});
  if (d.context.rate_hz > 0)
    plot::DragLineY("target", 1000.0 / d.context.rate_hz, rgb(255, 255, 255),
                    fmt::format("target {:.1f} ms ({:g} Hz)", 1000.0 / d.context.rate_hz, d.context.rate_hz).c_str());
  finish(c, p);
}

void draw_channels(PanelContext& c, const PanelSpec& p, float h) {
  if (!plot::BeginPlot(spec_for(c, p, p.id.c_str(), h))) return;
  const TrialData& d = *c.data;
  int i = 0;
  for (const auto& name : p.channels) {
    const bool truth = name.rfind("truth.", 0) == 0;
    const StreamColumns& st = truth ? d.truth : d.telemetry;
    const std::string col = truth ? name.substr(6) : name;
    if (st.is_real(col))
      plot::PlotLine(name.c_str(), st.time(), st.real(col), plot::palette(i++), {}, 2.0f, st.index(col));
    else
      plot::PlotLine(name.c_str(), st.time(), st.integer(col), plot::palette(i++));
  }
  finish(c, p);
}

// The line the pipeline detects in this frame (RoiLine), over the image at `origin` drawn `scale`
// screen pixels per image pixel; its status in the image's corner.
void draw_roi_line(const RoiImage& img, ImVec2 origin, float scale) {
  const RoiLine& l = img.line;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto at = [&](double v) {
    return ImVec2(origin.x + static_cast<float>((l.u_at(v) + 0.5) * scale), origin.y + static_cast<float>(v * scale));
  };
  if (l.valid) {
    dl->AddLine(at(l.roi_first_row), at(l.roi_last_row), kRoiLineColor, 2.0f);
    const ImVec2 p = at(l.lookahead_v_px);
    dl->AddCircleFilled(p, 4.0f, kRoiLineColor);
  }
  const std::string text = l.valid ? fmt::format("line: offset {:+.2f}, slope {:+.2f}", l.offset, l.slope)
                                   : fmt::format("line: {}", l.status.empty() ? "not run" : l.status);
  dl->AddText(ImVec2(origin.x + 4, origin.y + 2), l.valid ? kRoiLineColor : IM_COL32(255, 160, 0, 255), text.c_str());
}

void draw_roi(PanelContext& c, const PanelSpec& p, float w, float h) {
  ImGui::TextUnformatted(p.title.empty() ? "Camera ROI at cursor A" : p.title.c_str());
  TrialData const& d = *c.data;
  if (!d.frames_ready.load(std::memory_order_acquire)) {
    ImGui::TextDisabled("loading frames...");
    return;
  }
  if (d.frame_t_s.empty()) {
    ImGui::TextDisabled("no ROI frames recorded in this %s trial", d.info.kind.c_str());
    return;
  }
  const RoiImage* img = c.s.cursor_t ? c.s.source->frame_at(*c.s.cursor_t) : nullptr;
  if (!img) {
    ImGui::TextDisabled("no frame at or before the cursor (%zu frames)", d.frame_t_s.size());
    return;
  }
  ImGui::SameLine();
  ImGui::TextDisabled("  frame %zu/%zu at %.3f s, %dx%d", img->index + 1, d.frame_t_s.size(), img->t_s, img->width,
                      img->height);
  void* tex = c.services.texture ? c.services.texture(*img) : nullptr;
  if (!tex) return;
  const float avail_h = h - ImGui::GetTextLineHeightWithSpacing() - 4;
  const float scale = std::min(w / img->width, avail_h / img->height);
  ImGui::Image(tex, ImVec2(img->width * scale, img->height * scale));
  const ImVec2 at = ImGui::GetItemRectMin();
  c.s.report.images[p.id] = plot::Rect{at.x, at.y, img->width * scale, img->height * scale};
  draw_roi_line(*img, at, scale);
}

void draw_events(PanelContext& c, const PanelSpec& p, float h) {
  ImGui::TextUnformatted(p.title.empty() ? "Events (click: cursor A)" : p.title.c_str());
  const TrialData& d = *c.data;
  if (!d.events_ready.load(std::memory_order_acquire)) return;
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable((p.id + "_table").c_str(), 3, flags, ImVec2(0, h - ImGui::GetTextLineHeightWithSpacing())))
    return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("t, s", ImGuiTableColumnFlags_WidthFixed, 60);
  ImGui::TableSetupColumn("kind", ImGuiTableColumnFlags_WidthFixed, 95);
  ImGui::TableSetupColumn("detail", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableHeadersRow();
  std::size_t held = d.events.size();
  if (c.s.cursor_t)
    for (std::size_t i = 0; i < d.events.size(); ++i)
      if (d.events[i].t_s <= *c.s.cursor_t) held = i;
  for (std::size_t i = 0; i < d.events.size(); ++i) {
    const auto& e = d.events[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    char label[32];
    std::snprintf(label, sizeof label, "%.3f##ev%zu", e.t_s, i);
    if (ImGui::Selectable(label, i == held, ImGuiSelectableFlags_SpanAllColumns))
      c.actions.push_back([t = e.t_s](AppState& s) { set_cursor(s, t); });
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(to_string(e.kind));
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(e.detail.c_str());
  }
  ImGui::EndTable();
}

}  // namespace

void draw_map(PanelContext& c, const PanelSpec& p, float w, float h);  // map_panel.cpp
void draw_overlay(PanelContext& c, const PanelSpec& p, float h);       // overlay_panel.cpp
void draw_study(PanelContext& c, const PanelSpec& p, float w, float h);  // study_panel.cpp
void draw_video(PanelContext& c, const PanelSpec& p, float w, float h);  // video_panel.cpp

void draw_panel(PanelContext& c, const PanelSpec& p, float width, float height) {
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  c.s.report.panels[p.id] = plot::Rect{pos.x, pos.y, width, height};
  if (p.kind == PanelKind::study) {  // the store's campaigns: needs no trial open
    draw_study(c, p, width, height);
    return;
  }
  if (p.kind == PanelKind::overlay) {  // many trials: needs none open
    draw_overlay(c, p, height);
    return;
  }
  if (p.kind == PanelKind::agreement) {  // the whole store: needs none open
    draw_agreement(c, p, width, height);
    return;
  }
  if (!c.data) {
    ImGui::TextDisabled("%s: no trial open (pick one in the browser)", p.id.c_str());
    return;
  }
  switch (p.kind) {
    case PanelKind::states: draw_states(c, p, height); break;
    case PanelKind::pitch: draw_pitch(c, p, height); break;
    case PanelKind::foot_force: draw_feet(c, p, height); break;
    case PanelKind::ranges: draw_ranges(c, p, height); break;
    case PanelKind::velocity: draw_velocity(c, p, height); break;
    case PanelKind::loop_period: draw_loop(c, p, height); break;
    case PanelKind::plot: draw_channels(c, p, height); break;
    case PanelKind::roi: draw_roi(c, p, width, height); break;
    case PanelKind::map: draw_map(c, p, width, height); break;
    case PanelKind::events: draw_events(c, p, height); break;
    case PanelKind::video: draw_video(c, p, width, height); break;
    case PanelKind::overlay:
    case PanelKind::study:
    case PanelKind::agreement: break;  // drawn above
  }
}

}  // namespace s2d::console
