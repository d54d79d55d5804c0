# console/: the batch CLI `s2d` and the operator console `s2d-console`. May use agent/, db/, shared/.
add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(dds)
# plot engine and data model before the CLI: `s2d db attach-video` reads a video through the model
add_subdirectory(plot)
add_subdirectory(model)
add_subdirectory(cli)
# s2d-console: the application
add_subdirectory(app)
