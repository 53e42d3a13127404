// Same scenarios on the system's Mesa GLU and on softgl's GLU, each in its own
// glu_probe process on the recording GL layer; the outputs must agree.
#include "probe_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

// Compares two outputs line by line; words that parse as numbers must agree to
// a relative tolerance, everything else exactly.
static void expect_same_numbers(const std::string &mesa, const std::string &ours, double tol)
{
    auto a = split_lines(mesa), b = split_lines(ours);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    for (size_t i = 0; i < a.size(); i++) {
        auto wa = split_words(a[i]), wb = split_words(b[i]);
        ASSERT_EQ(wa.size(), wb.size()) << "line " << i << "\nmesa: " << a[i] << "\nours: " << b[i];
        for (size_t k = 0; k < wa.size(); k++) {
            char *ea, *eb;
            double da = strtod(wa[k].c_str(), &ea), db = strtod(wb[k].c_str(), &eb);
            if (*ea == 0 && *eb == 0 && ea != wa[k].c_str()) {
                EXPECT_NEAR(da, db, tol * std::max(1.0, std::fabs(da)))
                    << "line " << i << "\nmesa: " << a[i] << "\nours: " << b[i];
            } else {
                EXPECT_EQ(wa[k], wb[k]) << "line " << i;
            }
        }
    }
}

TEST(GluReference, MatricesMatchMesa)
{
    REQUIRE_SYSTEM_GLU();
    bool ok1, ok2;
    std::string mesa = run_probe(SYSTEM_LIBGLU, "matrix", &ok1);
    std::string ours = run_probe(OUR_LIBGLU, "matrix", &ok2);
    ASSERT_TRUE(ok1 && ok2);
    expect_same_numbers(mesa, ours, 1e-6);
}

TEST(GluReference, ProjectUnprojectMatchMesa)
{
    REQUIRE_SYSTEM_GLU();
    bool ok1, ok2;
    std::string mesa = run_probe(SYSTEM_LIBGLU, "project", &ok1);
    std::string ours = run_probe(OUR_LIBGLU, "project", &ok2);
    ASSERT_TRUE(ok1 && ok2);
    expect_same_numbers(mesa, ours, 1e-9);
}

TEST(GluReference, StringsMatchMesa)
{
    REQUIRE_SYSTEM_GLU();
    bool ok1, ok2;
    std::string mesa = run_probe(SYSTEM_LIBGLU, "strings", &ok1);
    std::string ours = run_probe(OUR_LIBGLU, "strings", &ok2);
    ASSERT_TRUE(ok1 && ok2);
    EXPECT_EQ(mesa, ours);
}
