# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks the title line Examples/mesh_network.py put on its picture (and wrote to
<network>.title.txt): the network's name, the method, the radius, the node and triangle counts
and the radius-ratio figures, each a number.

    python3 CheckExampleTitle.py TITLE_FILE NETWORK_NAME"""
import re
import sys

title = open(sys.argv[1]).read().strip()
print(title)
pattern = (re.escape(sys.argv[2]) + r", method (Conforming|Paper), r = [0-9.e+-]+: [1-9][0-9,]* nodes, "
           r"[1-9][0-9,]* triangles; radius ratio min [01][.][0-9]{3}, 1st percentile [01][.][0-9]{3}, "
           r"mean [01][.][0-9]{3}")
if not re.fullmatch(pattern, title):
    sys.exit("FAIL: the title does not read as expected (%s)" % pattern)
