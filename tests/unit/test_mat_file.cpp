// results.mat: what was written reads back with libmatio.
#include <gtest/gtest.h>
#include <matio.h>

#include "io/mat_file.hpp"

using namespace eyeplant;

TEST(MatFile, SummaryAndTableReadBack) {
  const std::string path = ::testing::TempDir() + "/eyeplant_results.mat";
  const nlohmann::json summary = {{"main_sequence", {{"duration_ms", {{"f", 2.5}}}}}, {"hist", {1, 2, 3}}, {"paradigm", "x"}, {"saccades", 3}};
  write_mat(path, summary, {"a", "b"}, {{1.0, 2.0}, {3.0, 4.0}, {5.0, 6.0}});
  mat_t* mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  matvar_t* f = Mat_VarRead(mat, "main_sequence_duration_ms_f");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(static_cast<const double*>(f->data)[0], 2.5);
  Mat_VarFree(f);
  matvar_t* h = Mat_VarRead(mat, "hist");
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->dims[1], 3u);
  Mat_VarFree(h);
  matvar_t* t = Mat_VarRead(mat, "saccade_table");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->dims[0], 3u);
  EXPECT_EQ(t->dims[1], 2u);
  EXPECT_EQ(static_cast<const double*>(t->data)[1], 3.0);  // column-major: row 1 of column a
  Mat_VarFree(t);
  EXPECT_EQ(Mat_VarRead(mat, "paradigm"), nullptr);  // strings stay in summary.json
  Mat_Close(mat);
}
