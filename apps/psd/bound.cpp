// psd bound: Theorem 3.8's confidence 1 - N K exp(-2 N epsilon^2), or the
// smallest epsilon reaching a confidence.
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "psd/dominance/bound.hpp"

namespace psd::cli {

Runner add_bound(CLI::App& app) {
  struct Args {
    long n = 0, k = 0;
    double epsilon = 0, confidence = 0;
  };
  auto args = std::make_shared<Args>();
  app.add_option("--n", args->n, "Number N of IID demonstrations")->required()->check(kPositive);
  app.add_option("--k", args->k, "Number K of reward features")->required()->check(kPositive);
  auto* e = app.add_option("--epsilon", args->epsilon, "CMF shift epsilon > 0: print the confidence");
  auto* c = app.add_option("--confidence", args->confidence, "Confidence in (0,1): print the smallest epsilon");
  e->excludes(c);
  return [args, e, c]() {
    const auto b = dominance::epsilon_and_confidence(args->n, args->k, e->count() ? std::optional(args->epsilon) : std::nullopt,
                                                     c->count() ? std::optional(args->confidence) : std::nullopt);
    if (e->count()) {
      std::cout << fmt::format("N = {}, K = {}, epsilon = {}: confidence 1 - N K exp(-2 N eps^2) = {:.10g}\n", args->n,
                               args->k, args->epsilon, b.confidence);
    } else {
      std::cout << fmt::format("N = {}, K = {}, confidence {}: epsilon = {:.10g}\n", args->n, args->k,
                               args->confidence, b.epsilon);
    }
    return 0;
  };
}

}  // namespace psd::cli
