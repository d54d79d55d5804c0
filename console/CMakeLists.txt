# console/: the batch CLI `s2d` (and, later, the operator console). May use agent/, db/, shared/.
add_subdirectory(campaign)
add_subdirectory(cli)
