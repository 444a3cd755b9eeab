madem_add_gtest(NAME test_contact_theory SOURCES unit/test_contact_theory.cpp LIBS madem_shared LABELS "unit;physics")
madem_add_gtest(NAME test_interpolator SOURCES unit/test_interpolator.cpp LIBS madem_shared LABELS "unit;table")
madem_add_gtest(NAME test_branch_builder SOURCES unit/test_branch_builder.cpp LIBS madem_shared LABELS "unit;table;physics")
