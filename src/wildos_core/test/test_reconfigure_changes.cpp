// ReconfigureChanges: the one line a nodelet logs for an accepted live change.
#include <gtest/gtest.h>

#include <cmath>

#include "wildos_core/util/reconfigure_changes.h"

namespace wildos {
namespace {

TEST(ReconfigureChanges, ListsOnlyWhatChangedOldToNewInOrder) {
  ReconfigureChanges c;
  c.add("alpha", 20.0, 10.0);
  c.add("epsilon", 0.001, 0.001);
  c.add("commitment", true, false);
  c.add("confirm_misses", 4, 4);
  c.add("estimator", std::string("robust"), std::string("paper"));
  EXPECT_EQ(c.str(), "alpha 20 -> 10, commitment true -> false, estimator 'robust' -> 'paper'");
  EXPECT_EQ(c.names(), (std::vector<std::string>{"alpha", "commitment", "estimator"}));
  EXPECT_TRUE(c.changed("alpha"));
  EXPECT_FALSE(c.changed("epsilon"));
}

TEST(ReconfigureChanges, NothingChangedIsEmpty) {
  ReconfigureChanges c;
  c.add("alpha", 20.0, 20.0);
  c.add("n", 3, 3);
  EXPECT_TRUE(c.empty());
  EXPECT_EQ(c.str(), "");
}

TEST(ReconfigureChanges, SmallValuesKeepTheirDigitsAndNaNIsAChange) {
  ReconfigureChanges c;
  c.add("epsilon", 0.001, 0.0001);
  c.add("tau", 0.5, std::nan(""));
  EXPECT_EQ(c.str(), "epsilon 0.001 -> 0.0001, tau 0.5 -> nan");
}

}  // namespace
}  // namespace wildos
