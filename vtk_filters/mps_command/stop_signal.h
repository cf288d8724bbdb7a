// SIGINT / SIGTERM ask a run to stop: the handler only records the signal, and the run
// checkpoints at the end of the step it is in and exits (run_command.cxx). A second
// signal of the same kind while it does so is recorded again, not fatal.
#pragma once

void install_stop_signal_handlers();
// 0 while no stop was asked, else the signal's number.
int stop_signal_received();
const char* stop_signal_name(int signal_number);
