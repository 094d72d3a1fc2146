#include "cubemono/lattice/gauge_field.h"

#include <numeric>
#include <stdexcept>

namespace cubemono {

namespace {

const char* kFaceNames[6] = {"z=+1/2", "z=-1/2", "y=-1/2", "x=+1/2", "y=+1/2", "x=-1/2"};

// Signed step of a horizontal side-face link i -> i + e_axis in the direction of s (+1 or -1).
int s_direction(const CubeLattice& l, const std::array<int, 3>& s, int axis) {
  const int n = l.n;
  if (axis == 0) return s[1] == 0 ? 1 : -1;  // along x: +s on y = -1/2, -s on y = +1/2
  return s[0] == n ? 1 : -1;                 // along y: +s on x = +1/2, -s on x = -1/2
}

}  // namespace

int site_gauge(const CubeLattice& l, int site) { return 2 * l.sites[site][2] >= l.n ? 0 : 1; }

int perimeter_coordinate(const CubeLattice& l, int site) {
  const int n = l.n;
  const auto& s = l.sites[site];
  if (s[1] == 0) return s[0];
  if (s[0] == n) return n + s[1];
  if (s[1] == n) return 3 * n - s[0];
  if (s[0] == 0) return 4 * n - s[1];
  throw std::logic_error("perimeter_coordinate: site is not on a side face");
}

std::vector<long long> link_flux_coefficients(const CubeLattice& l) {
  const long long n = l.n;
  std::vector<long long> c(l.links.size());
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    const int i = l.links[e][0], j = l.links[e][1], axis = l.link_axis[e];
    const auto& a = l.sites[i];
    const int gi = site_gauge(l, i), gj = site_gauge(l, j);
    long long value = 0;  // 4 n^2 int_i^j A.dl / B in the gauge of i; step d = +1 along axis
    if (axis != 2) {
      const bool top = a[2] == n, bottom = a[2] == 0;
      if (top || bottom) {
        // +-(B/2)(x yhat - y xhat): along x the integrand is -+y/2, along y +-x/2.
        long long sym = axis == 0 ? -(2LL * a[1] - n) : (2LL * a[0] - n);
        value = top ? sym : -sym;
        if (gi != (top ? 0 : 1)) throw std::logic_error("link_flux_coefficients: face in the wrong patch");
      } else {
        long long sigma = s_direction(l, a, axis);
        value = gi == 0 ? sigma * (5 * n - 4LL * a[2]) : -sigma * (4LL * a[2] + n);
      }
    }
    // Vertical links carry no A (it has no z component); a link across the cut is converted by
    // the transition function at the far site: Lambda/B = 3s/2, i.e. 6 n S in units of B/(4n^2).
    if (gi == 0 && gj == 1) value -= 6 * n * perimeter_coordinate(l, j);
    if (gi == 1 && gj == 0) value += 6 * n * perimeter_coordinate(l, j);
    c[e] = value;
  }
  return c;
}

std::vector<Rational> link_flux_coefficients_rational(const CubeLattice& l) {
  const long n = l.n;
  std::vector<Rational> c;
  auto phys = [&](int X) { return make_rational(2 * X - n, 2 * n); };
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    const int i = l.links[e][0], j = l.links[e][1];
    const auto& a = l.sites[i];
    const auto& b = l.sites[j];
    Rational x = phys(a[0]), y = phys(a[1]), z = phys(a[2]);
    Rational dx = phys(b[0]) - x, dy = phys(b[1]) - y, dz = phys(b[2]) - z;
    // The integrand is constant along a link where it matters, or linear: evaluate at the midpoint.
    Rational mx = x + dx / 2, my = y + dy / 2, mz = z + dz / 2;
    const bool gauge_one = 2 * a[2] >= n;
    Rational value = 0;
    if (dz == 0) {
      if (z == make_rational(1, 2) || z == make_rational(-1, 2)) {
        Rational sign = z > 0 ? Rational(1) : Rational(-1);
        value = sign * (mx * dy - my * dx) / 2;
      } else {
        // shat: +x on y = -1/2, +y on x = +1/2, -x on y = +1/2, -y on x = -1/2.
        Rational ds;
        if (my == make_rational(-1, 2)) ds = dx;
        else if (mx == make_rational(1, 2)) ds = dy;
        else if (my == make_rational(1, 2)) ds = -dx;
        else ds = -dy;
        if (gauge_one) value = ((make_rational(1, 2) - mz) + make_rational(1, 4)) * ds;
        else value = -((mz + make_rational(1, 2)) + make_rational(1, 4)) * ds;
      }
    }
    const bool gauge_one_j = 2 * b[2] >= n;
    if (gauge_one != gauge_one_j) {
      // s of site j in [0, 4), seam at x = y = -1/2.
      Rational bx = phys(b[0]), by = phys(b[1]), s;
      if (by == make_rational(-1, 2)) s = bx + make_rational(1, 2);
      else if (bx == make_rational(1, 2)) s = 1 + by + make_rational(1, 2);
      else if (by == make_rational(1, 2)) s = 2 + make_rational(1, 2) - bx;
      else s = 3 + make_rational(1, 2) - by;
      Rational lambda = make_rational(3, 2) * s;
      value += gauge_one ? Rational(-lambda) : lambda;
    }
    c.push_back(value);
  }
  return c;
}

std::string pi_multiple_text(const Rational& r) {
  if (r == 0) return "0";
  mpz_class num = r.get_num(), den = r.get_den();
  std::string sign = num < 0 ? "-" : "";
  mpz_class a = abs(num);
  std::string head = sign + (a == 1 ? "" : a.get_str()) + "pi";
  return den == 1 ? head : head + "/" + den.get_str();
}

long long reduce_phase(long long k, long long D) {
  long long r = k % (2 * D);
  return r < 0 ? r + 2 * D : r;
}

GaugeField gauge_field(const Rational& M, int nd) { return gauge_field(std::make_shared<const CubeLattice>(cube_lattice(nd)), M); }

GaugeField gauge_field(const CubeLattice& l, const Rational& M) {
  return gauge_field(std::make_shared<const CubeLattice>(l), M);
}

GaugeField gauge_field(std::shared_ptr<const CubeLattice> lattice, const Rational& M) {
  if (!lattice) throw std::invalid_argument("gauge_field: no lattice");
  const CubeLattice& l = *lattice;
  GaugeField f;
  f.lattice = lattice;
  f.M = M;
  const long long n = l.n;
  const long long q = M.get_den().get_si(), p = M.get_num().get_si();
  if (!M.get_den().fits_slong_p() || !M.get_num().fits_slong_p() || q > 1000000 || std::llabs(p) > 1000000)
    throw std::invalid_argument("gauge_field: M = " + to_string(M) + " has too large a numerator or denominator");
  f.D = 24 * n * n * q;
  // theta/pi = (M/3) C/(4 n^2) = p C / (12 n^2 q) = 2 p C / D.
  std::vector<long long> c = link_flux_coefficients(l);
  f.theta.resize(c.size());
  for (std::size_t e = 0; e < c.size(); ++e) f.theta[e] = reduce_phase(2 * p * c[e], f.D);
  return f;
}

long long oriented_theta(const GaugeField& f, const LinkIndex& links, int a, int b) {
  int s = links.signed_link(a, b);
  if (s == 0) throw std::logic_error("oriented_theta: not a link");
  return theta_along(f, s);
}

long long GaugeField::flux_per_plaquette() const {
  // (B/n^2)/pi = M/(3 n^2) = 8 p / D.
  return reduce_phase(8 * M.get_num().get_si(), D);
}

namespace {

// Oriented phase sum around plaquette p (over D, reduced), using theta_ji = -theta_ij.
long long plaquette_sum(const GaugeField& f, const LinkIndex& links, int p) {
  return reduce_phase(oriented_plaquette_sum(*f.lattice, links, f.theta, p), f.D);
}

std::vector<int> failing_plaquettes(const GaugeField& f, const LinkIndex& links) {
  std::vector<int> bad;
  const long long phi = f.flux_per_plaquette();
  for (std::size_t p = 0; p < f.lattice->plaquettes.size(); ++p)
    if (plaquette_sum(f, links, static_cast<int>(p)) != phi) bad.push_back(static_cast<int>(p));
  return bad;
}

}  // namespace

std::vector<int> failing_plaquettes(const GaugeField& f) { return failing_plaquettes(f, LinkIndex(*f.lattice)); }

std::string plaquette_description(const CubeLattice& l, int p) {
  const auto& s = l.sites[l.plaquettes[p][0]];
  return "plaquette " + std::to_string(p) + " on face " + kFaceNames[l.plaquette_face[p]] + " at (X,Y,Z)=(" +
         std::to_string(s[0]) + "," + std::to_string(s[1]) + "," + std::to_string(s[2]) + ")";
}

CheckList flux_checks(const GaugeField& f) {
  const CubeLattice& l = *f.lattice;
  CheckList lines;
  auto report = [&](bool ok, const std::string& what) { lines.add(ok, what); };
  const LinkIndex links(l);
  std::vector<int> bad = failing_plaquettes(f, links);
  long cut = 0;
  for (std::size_t p = 0; p < l.plaquettes.size(); ++p) {
    int gauges = 0;
    for (int k = 0; k < 4; ++k) gauges |= 1 << site_gauge(l, l.plaquettes[p][k]);
    cut += gauges == 3 ? 1 : 0;
  }
  std::string what = "plaquette flux: every oriented plaquette sum = B/(N_d-1)^2 = " +
                     pi_multiple_text(f.phase_over_pi(f.flux_per_plaquette())) + " mod 2pi (" +
                     std::to_string(l.plaquettes.size()) + " plaquettes, " + std::to_string(cut) + " cut by z = 0)";
  if (!bad.empty()) {
    what += "; fails at " + std::to_string(bad.size()) + ":";
    for (std::size_t k = 0; k < bad.size() && k < 8; ++k) what += " [" + plaquette_description(l, bad[k]) + "]";
  }
  report(bad.empty(), what);
  // Antisymmetry is structural (one phase per unordered link, read with a sign); check that the
  // two readings cancel and that no link is stored twice.
  bool antisym = true;
  for (std::size_t i = 0; i < links.site_count(); ++i)
    for (const auto& [nb, e] : links.neighbours(static_cast<int>(i))) {
      int back = links.signed_link(nb, static_cast<int>(i));
      long long forward = theta_along(f, e);
      long long backward = theta_along(f, back);
      antisym = antisym && reduce_phase(forward + backward, f.D) == 0;
      int count = 0;
      for (const auto& other : links.neighbours(static_cast<int>(i))) count += other.first == nb ? 1 : 0;
      antisym = antisym && count == 1;
    }
  report(antisym, "theta_ji = -theta_ij on every link (H is Hermitian)");
  // Total flux, from the unreduced B-coefficients (units of B/(4n^2)): the raw phase sums over all
  // plaquettes cancel exactly (each link twice, opposite ways), so the plaquette fluxes B/n^2,
  // which add to 6B = 2 pi M, are balanced by the seam plaquettes' raw winding of exactly -6B:
  // the Dirac string of the transition function, invisible mod 2 pi iff M is an integer.
  std::vector<long long> c = link_flux_coefficients(l);
  long long raw = 0, deficit = 0;
  for (std::size_t p = 0; p < l.plaquettes.size(); ++p) {
    long long sum = oriented_plaquette_sum(l, links, c, static_cast<int>(p));
    raw += sum;
    deficit += sum - 4;  // B/n^2 = 4 units
  }
  const long long n2 = static_cast<long long>(l.n) * l.n;
  bool total_ok = bad.empty() && raw == 0 && deficit == -24 * n2;
  report(total_ok, "total flux: " + std::to_string(l.plaquettes.size()) + " plaquettes x B/(N_d-1)^2 = 6B = " +
                       pi_multiple_text(Rational(f.M * 2)) + " = 2pi M, carried mod 2pi by the seam (raw winding " +
                       std::to_string(deficit / (4 * n2)) + "B)");
  return lines;
}

double estimated_dirac_bytes(int nd) {
  const double sites = 6.0 * (nd - 1.0) * (nd - 1.0) + 2.0;
  return 400.0 * sites + 16e6;
}

DiracCondition derive_dirac_condition(const CubeLattice& l) {
  DiracCondition d;
  std::vector<Rational> c = link_flux_coefficients_rational(l);
  const LinkIndex links(l);
  const Rational target = make_rational(1, static_cast<long>(l.n) * l.n);
  for (std::size_t p = 0; p < l.plaquettes.size(); ++p) {
    Rational mismatch = oriented_plaquette_sum(l, links, c, static_cast<int>(p)) - target;
    if (mismatch != 0) {
      d.constraining_plaquettes.push_back(static_cast<int>(p));
      d.constraints.push_back(mismatch);
    }
  }
  d.belt_winding = make_rational(3, 2) * 4;  // Lambda = 3Bs/2 over one period of s
  // B is allowed iff d B in 2 pi Z for every constraint d: B in 2 pi Z / G with G = gcd.
  mpz_class num_gcd = abs(d.belt_winding.get_num()), den_lcm = d.belt_winding.get_den();
  for (const Rational& r : d.constraints) {
    mpz_gcd(num_gcd.get_mpz_t(), num_gcd.get_mpz_t(), mpz_class(abs(r.get_num())).get_mpz_t());
    mpz_lcm(den_lcm.get_mpz_t(), den_lcm.get_mpz_t(), r.get_den().get_mpz_t());
  }
  Rational g(num_gcd, den_lcm);
  g.canonicalize();
  d.quantum_over_pi = Rational(2) / g;
  return d;
}

}  // namespace cubemono
