# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark programs: they print figures; nothing here is a test.
