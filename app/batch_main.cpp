// indentlab-batch: the headless runner. Parses the command
// line, builds the scene, starts the run; no physics here (app/batch/).

#include "batch/run.hpp"
#include "batch/signals.hpp"

int main(int argc, char** argv) {
  using namespace indentlab::app::batch;
  // First: a signal while the scene is read stops the run before its first step.
  install_signal_handlers();
  Args args;
  Prepared run;
  if (const auto done = prepare(argc, argv, args, run)) return *done;
  return run_batch(args, run);
}
