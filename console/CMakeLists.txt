# console/: the batch CLI `s2d` and the operator console `s2d-console`. May use agent/, db/, shared/.
add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(dds)
# s2d-console: plot engine, data model, application
add_subdirectory(plot)
add_subdirectory(model)
add_subdirectory(app)
# the paper's figures (the CLI's `s2d figures` and the console's study view)
add_subdirectory(figures)
# `s2d` last: it checks that every library it links is defined (`s2d db attach-video` reads a video
# through the model)
add_subdirectory(cli)
