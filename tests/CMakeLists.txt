madem_add_gtest(NAME test_contact_theory SOURCES unit/test_contact_theory.cpp LIBS madem_shared LABELS "unit;physics")
