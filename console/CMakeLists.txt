# console/: the batch CLI `s2d` and the operator console `s2d-console`. May use agent/, db/, shared/.
add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(dds)
add_subdirectory(cli)
# s2d-console: plot engine, data model, application
add_subdirectory(plot)
add_subdirectory(model)
add_subdirectory(app)
