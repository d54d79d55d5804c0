// The study view's part of the application state: which campaign and figure it shows, and the
// figures last computed from the store by its poller (console/figures/study_poller.hpp). Kept free
// of ImGui and GL.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace s2d::figures {
struct FigureSet;
class StudyPoller;
}  // namespace s2d::figures

namespace s2d::console {

struct StudyView {
  std::optional<std::string> campaign;  // none: every campaign in the store
  std::string figure = "fig7";          // one of figures::figure_names()
  std::shared_ptr<const figures::FigureSet> figures;  // what the panel draws; none until the first set
  std::int64_t generation = 0;          // the poller's generation `figures` came from
  std::vector<std::string> campaigns;   // the store's campaigns, for the picker
  std::int64_t trials_in_store = 0;     // at the last poll
  std::int64_t finished = 0;
  std::string error;                    // the last computation's failure
  std::shared_ptr<figures::StudyPoller> poller;  // watches the store on its own thread
};

}  // namespace s2d::console
