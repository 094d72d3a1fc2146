#include "cubemono/core/version.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/latex_polyhedral.h"
#include "cubemono/surface/tetrahedron_spectrum.h"
#include "numdiff.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("LaTeX values and names", "[latex]") {
  CHECK(latex_value(QSqrt2::sqrt2()) == "\\sqrt{2}");
  CHECK(latex_value(-QSqrt2::sqrt2()) == "-\\sqrt{2}");
  CHECK(latex_value(QSqrt2(make_rational(-1, 2))) == "-\\frac{1}{2}");
  CHECK(latex_value(QSqrt2(Rational(1), Rational(3))) == "1+3\\sqrt{2}");
  CHECK(latex_name("A1") == "A_1");
  CHECK(latex_name("H") == "H");
  CHECK(latex_name("Ebar") == "\\bar{E}");
  CHECK(latex_name("8C3bar") == "8\\bar{C}_3");
  CHECK(latex_name("12C2p") == "12C_2'");
  CHECK(latex_name("3C2") == "3C_2");
  CHECK(latex_label("E+T2") == "E \\oplus T_2");
  CHECK(latex_label("2H") == "2H");
  CHECK(latex_decomposition(branching(12)) == "A_1 \\oplus A_2 \\oplus E \\oplus T_1 \\oplus 2T_2");
}

TEST_CASE("the committed tables/ are exactly what the generator writes", "[latex]") {
  const std::string dir = std::string(CUBEMONO_SOURCE_DIR) + "/tables/";
  // Byte for byte but for the line that names the generating commit (test::without_provenance).
  auto committed = [&](const char* name) { return test::without_provenance(test::read_file(dir + name)); };
  CHECK(committed("table1_O_character_table.tex") ==
        test::without_provenance(latex_character_table(cached_character_table(cached_octahedral()))));
  CHECK(committed("table2_2O_character_table.tex") ==
        test::without_provenance(latex_character_table(cached_character_table(cached_binary_octahedral()))));
  CHECK(committed("table4_lll_branching.tex") == test::without_provenance(latex_branching_table(branching_table(12))));
  // As make-tables computes it: the M values concurrently.
  std::vector<SpectrumResult> columns = lowest_manifolds_for_each(18, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, 10);
  CHECK(committed("table3_spectrum.tex") == test::without_provenance(latex_spectrum_table(columns)));
  // The provenance line itself: the version and a commit (a hash, possibly -dirty, or unknown).
  const std::string fresh = latex_branching_table(branching_table(12));
  CHECK(fresh.find("% Made by: cubemono " + version() + " (commit " + commit() + ")\n") != std::string::npos);
}

TEST_CASE("Table I rows in the LaTeX match the paper's transcription", "[latex]") {
  std::string tex = latex_character_table(cached_character_table(cached_octahedral()));
  CHECK(tex.find("$T_1$ & $3$ & $0$ & $1$ & $-1$ & $-1$ \\\\") != std::string::npos);
  CHECK(tex.find("$O$ & $E$ & $8C_3$ & $6C_4$ & $3C_2$ & $6C_2'$ \\\\") != std::string::npos);
  std::string tex2 = latex_character_table(cached_character_table(cached_binary_octahedral()));
  CHECK(tex2.find("$G_2$ & $2$ & $-2$ & $1$ & $-1$ & $-\\sqrt{2}$ & $\\sqrt{2}$ & $0$ & $0$ \\\\") != std::string::npos);
  std::string tex4 = latex_branching_table(branching_table(12));
  CHECK(tex4.find("9 & $9/2$ & $G_1 \\oplus 2H$ \\\\") != std::string::npos);
}

TEST_CASE("the surfaces' Table III analogues: committed as generated, and the tetrahedron's M = 0 column exact", "[latex]") {
  const std::string dir = std::string(CUBEMONO_SOURCE_DIR) + "/tables/";
  std::vector<std::vector<SurfaceSpectrum>> spectra;
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"}) spectra.push_back(surface_table_spectra(surface));
  // A regression guard (the generator against its own output, committed from another machine),
  // paired with the checks below: by meaning, as Table III is (labels and degeneracies exactly,
  // each energy within a unit of its last digit; they are good to 1e-9).
  test::NumdiffRules rules;
  rules.separator = '&';
  rules.other = {test::FieldKind::Mixed, 1e-9};
  for (const auto& [name, text] : surface_table_files(spectra)) {
    INFO(name);
    const auto diffs = test::numdiff(test::without_provenance(test::read_file(dir + name)), test::without_provenance(text), rules);
    for (const std::string& d : diffs) INFO(d);
    CHECK(diffs.empty());
  }
  // Computed another way: the folded-torus closed form of the tetrahedron's mesh at M = 0
  // (tetrahedron_spectrum.h), grouped into its levels (gaps > 1, as its lowest gap is 13).
  const std::vector<double> closed = tetrahedron_mesh_eigenvalues(kSurfaceTableNd - 1);
  std::vector<std::pair<double, std::size_t>> levels;
  for (double e : closed) {
    if (!levels.empty() && e - levels.back().first < 1.0) ++levels.back().second;
    else levels.push_back({e, 1});
  }
  const SurfaceSpectrum& zero = spectra[0][0];
  REQUIRE(zero.manifolds.size() == 10);
  for (std::size_t k = 0; k < 10; ++k) {
    CHECK(zero.manifolds[k].energy == Approx(levels[k].first).margin(1e-8));
    CHECK(zero.manifolds[k].degeneracy == levels[k].second);
  }
  // Every column: the lowest Landau level's M + 1 states carry the exact branching.
  for (std::size_t s = 0; s < spectra.size(); ++s)
    for (const SurfaceSpectrum& column : spectra[s]) {
      INFO(column.surface << " M = " << column.M);
      const auto lll = level_decomposition(column.manifolds, static_cast<std::size_t>(column.M + 1));
      REQUIRE(lll.has_value());
      CHECK(*lll == surface_branching(column.surface, column.M));
    }
}
