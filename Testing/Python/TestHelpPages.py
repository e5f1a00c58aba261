#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The plugin's help pages (the "?" button of each proxy in the GUI).

paraview_add_plugin turns the proxies' <Documentation> into one HTML page per proxy,
<group>.<name>.html, and compiles them into <help dir>/JointMesh.qch, which the plugin embeds.
For every filter, source, reader and writer proxy of the given server-manager XML files this
checks that the XML has a short and a long description, that its page exists in the build tree,
shows both descriptions and names every property of the proxy with a description, and that the
.qch holds that page as it is (not an older one). Plain python3 (no ParaView)."""
import argparse
import html
import os
import re
import sqlite3
import sys
import xml.etree.ElementTree as ET
import zlib

PROXY_TAGS = {"SourceProxy", "CompoundSourceProxy", "Proxy", "WriterProxy", "PWriterProxy",
              "PSWriterProxy"}
# The property kinds ParaView's XSL (paraview_servermanager_convert_xml.xsl) puts on the page.
PROPERTY_TAGS = {"DoubleVectorProperty", "InputProperty", "IntVectorProperty",
                 "StringVectorProperty", "ProxyProperty", "IdTypeVectorProperty"}


def norm(text):
    return " ".join(html.unescape(text or "").split())


def proxies(xml_files):
    for path in xml_files:
        root = ET.parse(path).getroot()
        for group in root.iter("ProxyGroup"):
            for proxy in group:
                if proxy.tag in PROXY_TAGS:
                    yield path, group.get("name"), proxy


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--help-dir", required=True)
    ap.add_argument("--name", default="JointMesh")
    ap.add_argument("xml", nargs="+")
    a = ap.parse_args()

    errors = []
    qch = os.path.join(a.help_dir, a.name + ".qch")
    qch_files = {}
    if not os.path.isfile(qch):
        errors.append(f"{qch} missing: the help was not built (JOINTMESH_PLUGIN_HELP, "
                      "xmlpatterns, qhelpgenerator; see the configure log)")
    else:
        con = sqlite3.connect(f"file:{qch}?mode=ro", uri=True)
        # FileDataTable holds each file qCompress'ed: 4 bytes big-endian length, then zlib.
        qch_files = {name: zlib.decompress(bytes(data)[4:])
                     for name, data in con.execute(
                         "SELECT n.Name, d.Data FROM FileNameTable n "
                         "JOIN FileDataTable d ON d.Id = n.FileId WHERE d.Data IS NOT NULL")}
        con.close()

    count = 0
    for path, group, proxy in proxies(a.xml):
        count += 1
        name = proxy.get("name")
        where = f"{os.path.basename(path)}: {group}.{name}"
        doc = proxy.find("Documentation")
        if doc is None or not doc.get("short_help") or not doc.get("long_help") \
                or not norm(doc.text):
            errors.append(f"{where}: <Documentation> needs short_help, long_help and a text")
            continue
        page = f"{group}.{name}.html"
        page_path = os.path.join(a.help_dir, page)
        if not os.path.isfile(page_path):
            errors.append(f"{where}: page {page_path} missing")
            continue
        if qch_files and page not in qch_files:
            errors.append(f"{where}: {page} not in {qch}")
        elif qch_files and qch_files[page] != open(page_path, "rb").read():
            errors.append(f"{where}: the copy of {page} in {qch} is not the page (stale .qch)")
        text = open(page_path, encoding="utf-8").read()
        flat = norm(re.sub(r"<[^>]+>", " ", text))
        for what in (doc.get("long_help"), doc.text):
            if norm(what) not in flat:
                errors.append(f"{where}: page lacks the description '{norm(what)[:60]}...'")
        # One table row per property: <th>Name</th><td>its description</td>.
        rows = {norm(m.group(1)): norm(re.sub(r"<[^>]+>", " ", m.group(2)))
                for m in re.finditer(r"<th>([^<]*)</th>\s*<td>(.*?)</td>", text, re.S)}
        props = [p for p in proxy if p.tag in PROPERTY_TAGS]
        if not props:
            errors.append(f"{where}: no properties found in the XML")
        for prop in props:
            # The page heads each row with the property's label when it has one, else its name.
            pname = prop.get("label") or prop.get("name")
            pdoc = prop.find("Documentation")
            if pname not in rows:
                errors.append(f"{where}: page does not name property {pname}")
            elif pdoc is None or not norm(pdoc.text) or norm(pdoc.text) not in rows[pname]:
                errors.append(f"{where}: property {pname} has no description on the page")
        print(f"{page}: {len(props)} properties")

    if count == 0:
        errors.append("no proxies found in " + " ".join(a.xml))
    for e in errors:
        print("FAIL:", e)
    if errors:
        return 1
    print(f"OK: {count} proxies, each with its page and every property")
    return 0


if __name__ == "__main__":
    sys.exit(main())
