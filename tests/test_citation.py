"""How to cite: CITATION.cff (valid CFF 1.2.0, the paper as its reference), LICENSE (MIT), the README and the book.

The schema, tests/data/cff-schema-1.2.0.json, is the Citation File Format 1.2.0 schema (CC-BY-4.0) as shipped in
the cffconvert 2.0.0 wheel on PyPI (cffconvert/schemas/1.2.0/schema.json, sha256 below). cffconvert itself cannot
be installed beside the pinned environment: it requires jsonschema < 4, JupyterLab's server >= 4.18.
"""

from __future__ import annotations

import hashlib
import json
import re
import tomllib
from pathlib import Path

import jsonschema
import pytest
import yaml

import pendpaper

ROOT = Path(__file__).resolve().parent.parent
SCHEMA = Path(__file__).resolve().parent / "data" / "cff-schema-1.2.0.json"
SCHEMA_SHA256 = "0b8d22140da702d766df318dcff3a91af2f39521298dcf36d76315fd99cc169b"
PAPER_DOI = "10.1007/s00419-023-02473-6"
PAPER_TITLE = "Dynamics of multiple pendulum system under a translating and tilting pivot"
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
CFF = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
README = (ROOT / "README.md").read_text(encoding="utf-8")
CITE_PAGE = (ROOT / "book" / "cite.md").read_text(encoding="utf-8")
LICENSE = (ROOT / "LICENSE").read_text(encoding="utf-8")
BIB = (ROOT / "references.bib").read_text(encoding="utf-8")
REPOSITORY = "https://github.com/pendpaper/pendpaper"

MIT_TERMS = [  # the MIT License's operative sentences, whitespace-normalized
    "Permission is hereby granted, free of charge, to any person obtaining a copy of this software and associated "
    'documentation files (the "Software"), to deal in the Software without restriction, including without '
    "limitation the rights to use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the "
    "Software, and to permit persons to whom the Software is furnished to do so, subject to the following conditions:",
    "The above copyright notice and this permission notice shall be included in all copies or substantial portions "
    "of the Software.",
    'THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED',
]


def flat(text: str) -> str:
    """``text`` on one line, single-spaced, without blockquote markers."""
    return " ".join(" ".join(re.sub(r"^\s*>", "", line) for line in text.splitlines()).split())


def validator() -> jsonschema.Draft7Validator:
    schema = json.loads(SCHEMA.read_text(encoding="utf-8"))
    jsonschema.Draft7Validator.check_schema(schema)
    return jsonschema.Draft7Validator(schema, format_checker=jsonschema.Draft7Validator.FORMAT_CHECKER)


def paper() -> dict:
    (entry,) = [r for r in CFF["references"] if r.get("doi") == PAPER_DOI]
    return entry


def bibtex_entry(text: str, key: str) -> str:
    """The BibTeX entry ``key`` in ``text``: from ``@type{key,`` to its closing brace."""
    match = re.search(r"@\w+\{" + re.escape(key) + r",\n.*?\n\}", text, re.DOTALL)
    assert match, f"no BibTeX entry {key}"
    return match.group(0)


def test_the_schema_is_the_published_one():
    assert hashlib.sha256(SCHEMA.read_bytes()).hexdigest() == SCHEMA_SHA256
    assert json.loads(SCHEMA.read_text(encoding="utf-8"))["$id"].endswith("/1.2.0/schema.json")


def test_citation_cff_is_valid_cff_1_2_0():
    assert CFF["cff-version"] == "1.2.0"
    errors = [f"{'/'.join(map(str, e.absolute_path))}: {e.message}" for e in validator().iter_errors(CFF)]
    assert not errors, errors


@pytest.mark.parametrize("broken", [
    {"authors": None},                                          # a required key missing
    {"references": [{"type": "article", "title": "x"}]},        # a reference without authors
    {"doi": "doi:10.1007/s00419-023-02473-6"},                  # a DOI with its prefix
    {"licence": "MIT"},                                         # a key the format does not have
])
def test_the_schema_rejects_what_it_should(broken):
    """The validation above could pass on anything; these do not pass."""
    data = dict(CFF)
    for key, value in broken.items():
        if value is None:
            del data[key]
        else:
            data[key] = value
    assert list(validator().iter_errors(data))


def test_the_companion_is_the_software_with_the_packages_version_and_license():
    assert CFF["type"] == "software"
    assert str(CFF["version"]) == PROJECT["version"] == pendpaper.__version__
    assert CFF["repository-code"] == REPOSITORY
    (year,) = re.findall(r"^Copyright \(c\) (\d{4})", LICENSE, re.MULTILINE)
    assert CFF["date-released"][:4] == year
    assert CFF["license"] == PROJECT["license"] == "MIT"
    assert [a["name"] for a in CFF["authors"]] == [a["name"] for a in PROJECT["authors"]]


def test_the_paper_is_the_reference():
    entry = paper()
    assert entry["type"] == "article"
    assert entry["title"] == PAPER_TITLE
    assert entry["journal"] == "Archive of Applied Mechanics"
    assert (entry["volume"], entry["start"], entry["end"], entry["year"]) == (93, 3699, 3740, 2023)
    assert [(a["family-names"], a["given-names"]) for a in entry["authors"]] == [
        ("Bondada", "Ananya"), ("Nair", "Vinay G.")]
    assert CFF["preferred-citation"] == entry  # the paper is the work to cite first


def test_the_paper_in_citation_cff_is_the_books_bibliography_entry():
    bib = bibtex_entry(BIB, "bondada2023")
    fields = dict(re.findall(r"^\s*(\w+)\s*=\s*\{(.*)\},?$", bib, re.MULTILINE))
    entry = paper()
    assert fields["doi"] == entry["doi"]
    assert fields["title"] == entry["title"]
    assert fields["pages"] == f"{entry['start']}--{entry['end']}"
    assert (fields["volume"], fields["year"]) == (str(entry["volume"]), str(entry["year"]))


def test_license_is_mit_and_names_the_authors():
    assert PROJECT["license"] == "MIT"
    assert "LICENSE" in PROJECT.get("license-files", ["LICENSE"])
    assert LICENSE.startswith("MIT License\n")
    for term in MIT_TERMS:
        assert term in flat(LICENSE)
    (holder,) = re.findall(r"^Copyright \(c\) \d{4}(?:-\d{4})? (.+)$", LICENSE, re.MULTILINE)
    book = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))["author"]  # the book's footer
    assert holder == CFF["authors"][0]["name"] == PROJECT["authors"][0]["name"] == book


@pytest.mark.parametrize("name, text", [("README.md", README), ("book/cite.md", CITE_PAGE)])
def test_readme_and_book_say_how_to_cite(name, text):
    if name == "README.md":
        assert "\n## Cite\n" in text
        text = text.split("\n## Cite\n", 1)[1].split("\n## ", 1)[0]
    else:
        assert text.startswith("# How to cite\n")
    body = flat(text)
    assert "A. Bondada and V. G. Nair" in body and PAPER_TITLE in body and PAPER_DOI in body
    assert "*Archive of Applied Mechanics* **93**, 3699–3740 (2023)" in body
    # the paper's BibTeX, exactly as the book's bibliography has it
    assert bibtex_entry(text, "bondada2023") == bibtex_entry(BIB, "bondada2023")
    # the companion: its authors, its title and its version as CITATION.cff gives them
    assert CFF["authors"][0]["name"] in body
    assert flat(CFF["title"]) in body.replace("*", "")
    assert f"version {CFF['version']} ({CFF['date-released'][:4]})" in body
    assert CFF["repository-code"] in body
    assert "CITATION.cff" in body


def test_the_companions_bibtex_matches_citation_cff():
    entry = bibtex_entry(CITE_PAGE, "pendpaper")
    fields = dict(re.findall(r"^\s*(\w+)\s*=\s*\{(.*)\},?$", entry, re.MULTILINE))
    assert fields["version"] == str(CFF["version"])
    assert fields["year"] == CFF["date-released"][:4]
    assert fields["url"] == CFF["repository-code"]
    assert fields["author"] == "{" + CFF["authors"][0]["name"] + "}"
    assert fields["title"].replace(r"\&", "&") == CFF["title"]
    assert fields["license"] == CFF["license"]


def test_the_book_lists_the_page():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    files = [c["file"] for part in toc["parts"] for c in part["chapters"]]
    assert "book/cite" in files
