#include "madem_fe/elastic_law.h"

#include <utility>

#include "madem/error.hpp"
#include "madem_fe/lame_constants.h"
#include "madem/named_registry.hpp"
#include "madem_fe/neo_hookean.h"

namespace madem::fe {

using dealii::Tensor;

LinearElasticSmallStrain::LinearElasticSmallStrain(double E, double nu)
    : lambda_(lame_constants(E, nu).lambda), mu_(lame_constants(E, nu).mu) {
  if (!(E > 0.0) || !(nu > -1.0 && nu < 0.5)) throw Error("linear_elastic: need E > 0 and -1 < nu < 0.5");
}

namespace {
Tensor<2, 3> small_strain(const Tensor<2, 3>& F) {
  Tensor<2, 3> eps;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) eps[i][j] = 0.5 * (F[i][j] + F[j][i]) - (i == j ? 1.0 : 0.0);
  return eps;
}
}  // namespace

double LinearElasticSmallStrain::energy_density(const Tensor<2, 3>& F) const {
  const Tensor<2, 3> eps = small_strain(F);
  const double tr = trace(eps);
  return 0.5 * lambda_ * tr * tr + mu_ * scalar_product(eps, eps);
}

Tensor<2, 3> LinearElasticSmallStrain::first_piola_kirchhoff(const Tensor<2, 3>& F) const {
  const Tensor<2, 3> eps = small_strain(F);
  Tensor<2, 3> sigma = 2.0 * mu_ * eps;
  const double tr = trace(eps);
  for (unsigned i = 0; i < 3; ++i) sigma[i][i] += lambda_ * tr;
  return sigma;
}

Tensor<4, 3> LinearElasticSmallStrain::tangent(const Tensor<2, 3>&) const {
  Tensor<4, 3> A;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned J = 0; J < 3; ++J)
      for (unsigned k = 0; k < 3; ++k)
        for (unsigned L = 0; L < 3; ++L)
          A[i][J][k][L] = (i == J && k == L ? lambda_ : 0.0) + (i == k && J == L ? mu_ : 0.0) + (i == L && J == k ? mu_ : 0.0);
  return A;
}

namespace {
/// Any class with the three methods, behind the interface.
template <class Law>
class Adapted final : public ElasticLaw {
 public:
  explicit Adapted(Law law) : law_(std::move(law)) {}
  double energy_density(const Tensor<2, 3>& F) const override { return law_.energy_density(F); }
  Tensor<2, 3> first_piola_kirchhoff(const Tensor<2, 3>& F) const override { return law_.first_piola_kirchhoff(F); }
  Tensor<4, 3> tangent(const Tensor<2, 3>& F) const override { return law_.tangent(F); }

 private:
  Law law_;
};

template <class Law>
std::unique_ptr<ElasticLaw> adapt(double E, double nu) {
  return std::make_unique<Adapted<Law>>(Law(E, nu));
}

using Factory = std::unique_ptr<ElasticLaw> (*)(double, double);
const NamedRegistry<Factory>& registry() {
  static const NamedRegistry<Factory> r{"elastic law",
                                        {{"neo_hookean", adapt<NeoHookean<3>>}, {"linear_elastic", adapt<LinearElasticSmallStrain>}}};
  return r;
}
}  // namespace

const std::vector<std::string>& elastic_law_names() {
  static const std::vector<std::string> names = registry().names();
  return names;
}

std::unique_ptr<ElasticLaw> make_elastic_law(const std::string& name, double E, double nu) {
  try {
    return registry().at(name)(E, nu);
  } catch (const Error& e) {
    throw Error(std::string("fe_contact: ") + e.what());
  }
}

}  // namespace madem::fe
