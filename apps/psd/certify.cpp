// psd certify: Theorem 3.8 as a certificate of PSD over the demonstrator
// population (docs/math.md: eq. (37) and the reading of Appendix B).
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>

#include "commands.hpp"
#include "psd/core/file.hpp"
#include "psd/dominance/bound.hpp"
#include "psd/dominance/certificate.hpp"
#include "psd/io/json.hpp"

namespace psd::cli {

Runner add_certify(CLI::App& app) {
  struct Args {
    std::string demos, imitator, sense = "cost", json;
    double epsilon = 0, confidence = 0;
  };
  auto args = std::make_shared<Args>();
  app.add_option("--demos", args->demos, "Demonstrations CSV: N IID draws from the demonstrator population")->required();
  app.add_option("--imitator", args->imitator, "Imitator samples CSV (same feature columns)")->required();
  auto* e = app.add_option("--epsilon", args->epsilon, "CMF shift epsilon in (0, 1] of eq. (37)");
  auto* c = app.add_option("--confidence", args->confidence,
                           "Confidence in (0, 1): epsilon is then the smallest with 1 - N K exp(-2 N eps^2) >= it");
  e->excludes(c);
  app.add_option("--sense", args->sense, "cost (lower is better) or reward")->capture_default_str();
  app.add_option("--json", args->json, "Also write the certificate as JSON to FILE, or to standard output with '-'");
  return [args, e, c]() {
    const Sense sense = parse_sense(args->sense);
    const SamplePair data = io::read_sample_pair(args->demos, args->imitator);
    const double epsilon = dominance::certificate_epsilon(data.demos.size(), data.demos.num_features(),
                                                          e->count() ? std::optional(args->epsilon) : std::nullopt,
                                                          c->count() ? std::optional(args->confidence) : std::nullopt);
    const auto r = dominance::certify_generalization(data.imitator, data.demos, epsilon, sense);
    const nlohmann::json j = io::to_json(r);
    std::ostream& text = args->json == "-" ? std::cerr : std::cout;
    text << fmt::format("N = {} demonstrations, K = {}, epsilon = {:.6g}: confidence 1 - N K exp(-2 N eps^2) = {:.6g}\n",
                        r.n_demos, r.k, r.epsilon, r.confidence);
    text << fmt::format("shifted distribution P^N+ (eq. 37): {} realizable support points, unrealizable mass {:.6g}\n",
                        r.support_points, r.unrealizable_mass);
    if (r.extra_shift > 0)
      text << fmt::format("K = {}: [F - eps]_+ is not a CMF here; a CMF below it moves {:.6g} more mass to the best value "
                          "(docs/math.md)\n",
                          r.k, r.extra_shift);
    text << fmt::format("matched subdominance OT_subdom_1,0(imitator, P^N+) (worst case of the unrealizable mass): {:.6g}\n",
                        r.matched_value);
    text << (r.certified ? fmt::format("certified: PSD over the demonstrator population with probability >= {:.6g} (Theorem 3.8)\n",
                                       r.confidence)
                         : std::string("not certified: the imitator does not dominate the shifted distribution\n"));
    if (args->json == "-") std::cout << j.dump(2) << "\n";
    else if (!args->json.empty()) write_file_atomic(args->json, j.dump(2) + "\n");
    return 0;
  };
}

}  // namespace psd::cli
