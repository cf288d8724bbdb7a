#include "probe_sampler.h"

void ProbeSampler::sample_if_due() {
  const double interval = sim_.spec().time.probe_interval;
  const long step = sim_.steps();
  if (interval > 0.0 && step > 0 && step < position_.next_step) return;
  output_.WriteProbes(sim_.time(), sim_.probes().read(sim_.particles()));
  if (interval > 0.0) position_.next_step = sim_.steps_to_reach(static_cast<double>(++position_.samples) * interval);
}
