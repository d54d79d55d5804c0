# s2d_stats: the paper's statistics (Wilson, Fisher, CMH + MH odds ratio, logistic dose–response
# with bootstrap, Mann–Whitney, Cohen's kappa) and the Table 8 ablation analysis.
# Boost.Math and Eigen are private: the public headers (stats.hpp, ablation.hpp) use neither.
add_library(s2d_stats STATIC
  binomial.cpp
  fisher.cpp
  cmh.cpp
  logistic.cpp
  bootstrap.cpp
  mann_whitney.cpp
  kappa.cpp
  ablation.cpp
  ablation_csv.cpp
  ablation_json.cpp
)
target_include_directories(s2d_stats PUBLIC ${S2D_ROOT})
if(TARGET Boost::headers)
  set(_s2d_boost Boost::headers)
else()
  set(_s2d_boost Boost::boost)
endif()
# nlohmann_json is public only because ablation_json.hpp returns a nlohmann::json.
target_link_libraries(s2d_stats PUBLIC s2d_shared nlohmann_json::nlohmann_json PRIVATE Eigen3::Eigen ${_s2d_boost})
