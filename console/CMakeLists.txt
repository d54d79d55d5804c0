# console/: the batch CLI `s2d` (and, later, the operator console). May use agent/, db/, shared/.
add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(dds)
add_subdirectory(cli)
