# The trace labels on hand-made telemetry (Section 5.4): the overshoot criterion and its dwell window.
s2d_add_test(test_labels SOURCES test_stair_labels.cpp LIBS s2d_labels)
