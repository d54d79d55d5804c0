#include "console/figures/figure_files.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <filesystem>
#include <fstream>

#include "console/app/gl_render.hpp"
#include "console/figures/figure_csv.hpp"
#include "shared/core/error.hpp"

namespace s2d::figures {
namespace fs = std::filesystem;

namespace {
constexpr int kSettleFrames = 3;  // ImGui sizes child windows and wrapped text over its first frames

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw ConfigError(fmt::format("{}: cannot write", p.string()));
}
}  // namespace

std::vector<std::string> figure_files(const FigureSet& s, const std::string& name) {
  std::vector<std::string> out;
  const auto csvs = figure_csv(s, name);
  if (csvs.empty()) return out;
  out.push_back(name + ".png");
  for (const auto& c : csvs) out.push_back(c.name);
  return out;
}

std::vector<WrittenFigure> write_figures(const FigureSet& s, const WriteOptions& o) {
  const fs::path dir(o.out_dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw ConfigError(fmt::format("--out {}: exists and is not a folder", o.out_dir));
  if (!o.force)
    for (const auto& name : figure_names())
      for (const auto& f : figure_files(s, name))
        if (fs::exists(dir / f, ec))
          throw ConfigError(fmt::format("--out {}: {} exists (give --force to overwrite)", o.out_dir, f));
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError(fmt::format("--out {}: cannot create the folder: {}", o.out_dir, ec.message()));

  std::vector<WrittenFigure> written;
  console::HeadlessRenderer r(o.width_px, o.height_px);
  for (const auto& name : figure_names()) {
    const auto csvs = figure_csv(s, name);
    if (csvs.empty()) continue;
    WrittenFigure w;
    w.name = name;
    const auto draw = [&] {
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(static_cast<float>(o.width_px), static_cast<float>(o.height_px)));
      ImGui::Begin("##figure", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
      const ImVec2 avail = ImGui::GetContentRegionAvail();
      w.transforms.clear();
      draw_figure(s, name, avail.x, avail.y, &w.transforms);
      ImGui::End();
    };
    for (int i = 0; i < kSettleFrames; ++i) r.frame_with(draw);
    w.png = (dir / (name + ".png")).string();
    console::write_png(r.pixels(), w.png);
    for (const auto& c : csvs) {
      const fs::path p = dir / c.name;
      write_text(p, c.text);
      w.csvs.push_back(p.string());
    }
    written.push_back(std::move(w));
  }
  return written;
}

}  // namespace s2d::figures
