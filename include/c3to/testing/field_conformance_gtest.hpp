#pragma once
// GoogleTest tests over the conformance checks (c3to/testing/field_conformance.hpp):
//
//   std::shared_ptr<c3to::FieldSource> make_my_field(const c3to::testing::FieldRequest& r) { ... }
//   c3to::testing::FieldContract my_contract() { c3to::testing::FieldContract c; c.accuracy = 0.1; return c; }
//   C3TO_FIELD_CONFORMANCE_TESTS(MyField, make_my_field, my_contract(), c3to::testing::standard_world())
//
// defines the tests MyField.geometry, MyField.status, MyField.batch and MyField.threads, and
// `c3to::testing::ConformanceSuite& MyField_conformance_suite()`, whose field() other tests may
// use (declare it there). Use it at namespace scope, outside any anonymous namespace. The field
// is built once per unknown_space value and shared by the tests of the suite.

#include <c3to/testing/field_conformance.hpp>

#include <gtest/gtest.h>

#include <memory>

#define C3TO_DETAIL_CONFORMANCE_TEST(Suite, Check)                                                 \
  TEST(Suite, Check) {                                                                            \
    const ::c3to::testing::Violations v = Suite##_conformance_suite().Check();                    \
    EXPECT_TRUE(v.empty()) << v.size() << " violations of the field contract:\n"                  \
                           << ::c3to::testing::format(v);                                         \
  }

#define C3TO_FIELD_CONFORMANCE_TESTS(Suite, factory, contract, world)                              \
  ::c3to::testing::ConformanceSuite& Suite##_conformance_suite() {                                \
    static ::c3to::testing::ConformanceSuite suite((factory), (contract), (world));               \
    return suite;                                                                                 \
  }                                                                                               \
  C3TO_DETAIL_CONFORMANCE_TEST(Suite, geometry)                                                    \
  C3TO_DETAIL_CONFORMANCE_TEST(Suite, status)                                                      \
  C3TO_DETAIL_CONFORMANCE_TEST(Suite, batch)                                                       \
  C3TO_DETAIL_CONFORMANCE_TEST(Suite, threads)
