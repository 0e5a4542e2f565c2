# SPDX-License-Identifier: GPL-3.0-or-later
"""The plugin's help pages (ParaView's Help button on every MGM proxy): the build writes a
page per proxy of Plugin/*.xml, with its label and documentation, into the plugin's Qt
help collection."""
import glob
import html
import os
import re
import xml.etree.ElementTree as ElementTree

from mgm_testing import BUILD_DIR, SOURCE_DIR

HELP = os.path.join(BUILD_DIR, "Plugin", "paraview_help")
PROXY_TAGS = ("SourceProxy", "Proxy")


def proxies():
    found = []
    for path in sorted(glob.glob(os.path.join(SOURCE_DIR, "Plugin", "*.xml"))):
        for group in ElementTree.parse(path).getroot().iter("ProxyGroup"):
            for proxy in group:
                documentation = proxy.find("Documentation")
                if proxy.tag in PROXY_TAGS and documentation is not None:
                    found.append((group.get("name"), proxy.get("name"), proxy.get("label") or proxy.get("name"),
                                  documentation.get("long_help") or ""))
    return found


def text(path):
    return re.sub(r"\s+", " ", html.unescape(re.sub(r"<[^>]+>", " ", open(path).read())))


def test_every_proxy_has_its_page():
    listed = proxies()
    assert len(listed) >= 14, listed
    for group, name, label, long_help in listed:
        page = glob.glob(os.path.join(HELP, "*.%s.html" % name))
        assert page, "no help page for %s (%s)" % (label, name)
        words = text(page[0])
        assert label in words, label
        assert long_help.split(".")[0] in words, "%s: its documentation is not on its page" % label


def test_the_help_collection_is_built():
    collection = os.path.join(HELP, "MGMPlugin.qch")
    assert os.path.getsize(collection) > 10000, collection
    assert "MGM Mapping" in text(os.path.join(HELP, "filters.MGMMapping.html"))
