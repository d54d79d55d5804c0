// SIGINT / SIGTERM as a flag for the long-running DDS commands (`s2d record`, `s2d trial start
// --wait`): the first signal asks them to stop cleanly (close open trials, send stop); they poll it.
#pragma once

namespace s2d::console {

void install_stop_signals();  // SIGINT and SIGTERM set the flag
bool stop_requested();

}  // namespace s2d::console
