// results.mat: what was written reads back with libmatio (and, in tests/octave, with GNU Octave).
#include <gtest/gtest.h>
#include <matio.h>

#include "eyeplant/io/mat_file.hpp"

using namespace eyeplant;

TEST(MatFile, SummaryTextAndTableOfColumnsReadBack) {
  const std::string path = ::testing::TempDir() + "/eyeplant_results.mat";
  const nlohmann::json summary = {
      {"main_sequence", {{"duration_ms", {{"f", 2.5}}}}}, {"hist", {1, 2, 3}}, {"paradigm", "x-y"}, {"saccades", 3}};
  write_mat(path, summary, {{"a", {1.0, 3.0, 5.0}}, {"b.c", {2.0, 4.0, 6.0}}});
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
  matvar_t* p = Mat_VarRead(mat, "paradigm");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->class_type, MAT_C_CHAR);
  EXPECT_EQ(std::string(static_cast<const char*>(p->data), p->dims[1]), "x-y");
  Mat_VarFree(p);
  matvar_t* t = Mat_VarRead(mat, "saccade_table");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->class_type, MAT_C_STRUCT);
  matvar_t* b = Mat_VarGetStructFieldByName(t, "b_c", 0);  // names made MATLAB identifiers
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->dims[0], 3u);
  EXPECT_EQ(b->dims[1], 1u);
  EXPECT_EQ(static_cast<const double*>(b->data)[2], 6.0);
  Mat_VarFree(t);
  Mat_Close(mat);
}

TEST(MatFile, ColumnsOfDifferentLengthsAreRefused) {
  const std::string path = ::testing::TempDir() + "/eyeplant_bad.mat";
  EXPECT_THROW(write_mat(path, nlohmann::json::object(), {{"a", {1.0}}, {"b", {1.0, 2.0}}}), std::runtime_error);
}
