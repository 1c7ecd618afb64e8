"""The layout rules of meshlap.report.layout, on small PDFs that break one rule each.

Each test compiles a few lines of Typst (same page and margins as report.typ) with one figure
made by meshlap.report.figures, and asserts that the checker reports exactly the broken rule.
The built report itself is checked in tests/test_pipeline.py.
"""

from __future__ import annotations

import pytest
from meshlap.report import figures, layout

typst = pytest.importorskip("typst")
pytest.importorskip("pypdf")

PAGE = '#set page(paper: "a4", margin: (x: 2.2cm, y: 2.4cm))\n'
TEXT = "Plain text that fills a line of the page for the blank-page rule. " * 12


def _plot(path, *, fontsize=9.0, size=(4.0, 2.0), dpi=100):
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, dpi=dpi)
    ax = fig.subplots()
    ax.plot([0, 1], [0, 1])
    ax.set_title("a title", fontsize=fontsize)
    ax.tick_params(labelsize=fontsize)
    return figures.save_figure(fig, path, dpi=dpi)


def _pdf(tmp_path, body):
    src = tmp_path / "doc.typ"
    src.write_text(PAGE + body)
    out = tmp_path / "doc.pdf"
    typst.compile(str(src), output=str(out), root=str(tmp_path), ignore_system_fonts=True)
    return out


@pytest.fixture
def figdir(tmp_path):
    d = tmp_path / "figs" / "01_demo"
    d.mkdir(parents=True)
    return d


def _figure(name, width, caption="A figure."):
    return (f'#figure(image("figs/01_demo/{name}", width: {width}), caption: [{caption}])'
            " <f>\n")


def test_a_good_page_has_no_problems(tmp_path, figdir):
    _plot(figdir / "ok.png")
    pdf = _pdf(tmp_path, f"{TEXT}\nAs @f shows.\n" + _figure("ok.png", "60%") + TEXT)
    assert layout.check_pdf(pdf, figures_dir=tmp_path / "figs") == []


def test_a_figure_wider_than_the_text_block(tmp_path, figdir):
    _plot(figdir / "wide.png")
    pdf = _pdf(tmp_path, f"As @f shows. {TEXT}\n" + _figure("wide.png", "20cm") + TEXT)
    problems = layout.check_pdf(pdf, figures_dir=tmp_path / "figs")
    assert any("larger than the text block" in p for p in problems), problems


def test_labels_that_print_under_7_pt(tmp_path, figdir):
    # 9 pt at 100 dpi in a PNG cropped to 359 pixels, printed 1.6 inches wide: 4.0 pt
    _plot(figdir / "small.png")
    pdf = _pdf(tmp_path, f"As @f shows. {TEXT}\n" + _figure("small.png", "1.6in") + TEXT)
    problems = layout.check_pdf(pdf, figures_dir=tmp_path / "figs")
    assert any("01_demo/small.png" in p and "4.0 pt" in p for p in problems), problems
    # printed at its own width the same figure passes
    pdf = _pdf(tmp_path, f"As @f shows. {TEXT}\n" + _figure("small.png", "4in") + TEXT)
    assert layout.check_pdf(pdf, figures_dir=tmp_path / "figs") == []


def test_a_figure_after_the_bibliography(tmp_path, figdir):
    _plot(figdir / "late.png")
    (tmp_path / "refs.bib").write_text("@book{k, author={A. B}, title={T}, year={2000}}\n")
    body = (f"As @f shows @k. {TEXT}\n#bibliography(\"refs.bib\")\n#pagebreak()\n"
            + _figure("late.png", "50%"))
    problems = layout.check_pdf(_pdf(tmp_path, body), figures_dir=tmp_path / "figs")
    assert any("after the bibliography" in p for p in problems), problems


def test_a_table_after_the_bibliography(tmp_path, figdir):
    (tmp_path / "refs.bib").write_text("@book{k, author={A. B}, title={T}, year={2000}}\n")
    body = (f"As @t shows @k. {TEXT}\n#bibliography(\"refs.bib\")\n#pagebreak()\n"
            "#figure(table(columns: 2, [a], [1]), caption: [Late.]) <t>\n")
    problems = layout.check_pdf(_pdf(tmp_path, body), figures_dir=tmp_path / "figs")
    assert any("after the bibliography" in p for p in problems), problems


def test_figures_cited_out_of_order_and_far_away(tmp_path, figdir):
    _plot(figdir / "a.png")
    body = ('#figure(image("figs/01_demo/a.png", width: 40%), caption: [One.]) <a>\n'
            '#figure(image("figs/01_demo/a.png", width: 40%), caption: [Two.]) <b>\n'
            + "#pagebreak()\n" * 3 + "See @b, then @a.\n")
    problems = layout.check_pdf(_pdf(tmp_path, body), figures_dir=tmp_path / "figs")
    assert any("not by their numbers" in p for p in problems), problems
    assert any("Figure 1 is on page 1, first cited on page 4" in p for p in problems), problems
    assert any("blank at the bottom" in p for p in problems), problems


@pytest.mark.parametrize("text, found", [
    ("stays between 38 and 38 while", ["38 and 38"]),
    ("falls from 0.146 to 0.146.", ["0.146 to 0.146"]),
    ("give 1.2×10⁻³ and 1.2×10⁻³ each", ["1.2×10⁻³ and 1.2×10⁻³"]),
    ("stays between 38 and 40 while", []),
    ("from 0.146 to 0.1460", []),  # printed differently: a different claim
    ("levels 1 and 16, ranks 1 to 10", []),
    ("between 3.8 and 38", []),
])
def test_duplicate_phrases(text, found):
    assert layout.duplicate_phrases(text) == found


def test_main_exit_codes(tmp_path, figdir, capsys):
    _plot(figdir / "wide.png")
    pdf = _pdf(tmp_path, f"As @f shows. {TEXT}\n" + _figure("wide.png", "20cm") + TEXT)
    assert layout.main([str(pdf), str(tmp_path / "figs")]) == 1
    assert "larger than the text block" in capsys.readouterr().out
    assert layout.main([]) == 2


def test_placed_images_report_the_printed_size(tmp_path, figdir):
    from pypdf import PdfReader

    _plot(figdir / "ok.png", size=(4.0, 2.0), dpi=100)
    pdf = _pdf(tmp_path, "As @f shows.\n" + _figure("ok.png", "8cm"))
    (placed,) = layout.placed_images(PdfReader(str(pdf)))
    assert placed.page == 0
    assert placed.width_pt == pytest.approx(8 * layout.CM, rel=1e-3)
    assert placed.height_pt / placed.width_pt == pytest.approx(
        placed.height_px / placed.width_px, rel=2e-2)


def test_lib_typ_says_equal_numbers_once(tmp_path):
    """report/lib.typ's sentence helpers, compiled: an equal pair is said once."""
    from pathlib import Path

    from pypdf import PdfReader

    lib = Path(__file__).resolve().parents[1] / "report" / "lib.typ"
    (tmp_path / "lib.typ").write_text(lib.read_text())
    body = ('#import "lib.typ": *\n'
            'A #span("38", "38"). B #span("0.2", "0.4"). C #fromto("1", "1"). '
            'D #fromto("1", "2"). E give #pair("0.146", "0.146"). F #pair("1", "2"). '
            'G #names(("a",)). H #names(("a", "b", "c")).\n')
    text = " ".join(PdfReader(str(_pdf(tmp_path, body))).pages[0].extract_text().split())
    for said in ("A at 38.", "B between 0.2 and 0.4.", "C 1 throughout.", "D from 1 to 2.",
                 "E give 0.146 each.", "F 1 and 2.", "G a.", "H a, b and c."):
        assert said in text, (said, text)
    assert layout.duplicate_phrases(text) == []


@pytest.mark.parametrize("text, found", [
    ("at most #D.k; otherwise", [(1, "#D.k;")]),
    ("a\n#x; b #f(1, \"a;)\")[c]; d #(y); e #r.at(\"k\").v;", [
        (2, "#x;"), (2, '#f(1, "a;)")[c];'), (2, "#(y);"), (2, '#r.at("k").v;')]),
    ("at most #D.k\\; otherwise", []),  # escaped: the semicolon prints
    ("#let x = 1; #set text(size: 9pt); #if a [b;] else [c;]", []),  # statements
    ("#D.k, #D.k. #D.k: \\#x; `#x;` // #x;", []),
])
def test_swallowed_semicolons(text, found):
    assert layout.swallowed_semicolons(text) == found


def test_a_swallowed_semicolon_is_what_typst_does(tmp_path):
    """The pattern the check looks for really loses the ';' in the PDF, and \\; keeps it."""
    from pypdf import PdfReader

    pdf = _pdf(tmp_path, "#let n = 12\nA #n; B. C #(n); D. E #n\\; F.\n")
    text = " ".join(PdfReader(str(pdf)).pages[0].extract_text().split())
    assert "12;" not in text.split("E")[0] and "12; F" in text
    assert layout.swallowed_semicolons("A #n; B. C #(n); D. E #n\\; F.") == [
        (1, "#n;"), (1, "#(n);")]


def test_the_report_sources_have_no_swallowed_semicolon():
    assert layout._report_sources(), "report/*.typ not found"
    assert layout.check_sources(layout._report_sources()) == []


def test_main_reports_a_source_problem(tmp_path, figdir, monkeypatch, capsys):
    bad = tmp_path / "bad.typ"
    bad.write_text("at most #D.k; otherwise\n")
    monkeypatch.setattr(layout, "_report_sources", lambda: [bad])
    _plot(figdir / "ok.png")
    pdf = _pdf(tmp_path, f"{TEXT}\nAs @f shows.\n" + _figure("ok.png", "60%") + TEXT)
    assert layout.main([str(pdf), str(tmp_path / "figs")]) == 1
    assert "bad.typ:1: '#D.k;' drops its ';'" in capsys.readouterr().out


# One sentence, with no full stop, long enough to run over two pages.
LONG = " ".join(f"word{k}" for k in range(900))


# top: called on page 2, so it opens page 2 mid-sentence; bottom: called on page 1, it ends
# page 1 while the sentence goes on to page 2
@pytest.mark.parametrize("placement, at", [("top", 600), ("bottom", 200)])
def test_a_float_that_cuts_a_sentence(tmp_path, figdir, placement, at):
    _plot(figdir / "ok.png")
    half = LONG.split(" ")
    call = (f'#figure(placement: {placement}, image("figs/01_demo/ok.png", width: 60%), '
            'caption: [A figure.]) <f>')
    body = " ".join(half[:at]) + " (as @f shows) " + call + " " + " ".join(half[at:]) + ".\n"
    pdf = _pdf(tmp_path, body)
    problems = layout.check_pdf(pdf, figures_dir=tmp_path / "figs", sentence_cuts=True)
    cuts = [p for p in problems if "cuts a sentence" in p]
    assert len(cuts) == 1 and "Figure 1" in cuts[0], problems
    assert layout.check_pdf(pdf, figures_dir=tmp_path / "figs") == []  # not yet a rule


def test_a_float_between_paragraphs_cuts_nothing(tmp_path, figdir):
    _plot(figdir / "ok.png")
    call = ('#figure(placement: none, image("figs/01_demo/ok.png", width: 60%), '
            'caption: [A figure.]) <f>')
    body = f"{TEXT}\nAs @f shows, {LONG}.\n\n{call}\n\n{LONG}.\n"
    items = layout.reading_order(__import__("pypdf").PdfReader(str(_pdf(tmp_path, body))), [])
    assert [kind for _, kind, _ in items].count("float") == 1
    assert layout.cut_sentences(items) == []


def test_cut_sentences_reads_the_line_before_the_float():
    items = [(0, "body", "the sentence runs on"), (0, "float", "Figure 2"),
             (1, "body", "and ends here."), (1, "float", "Table 1"), (1, "body", "Next."),
             (1, "body", "an equation ends the sentence, (9)"), (1, "float", "Figure 3"),
             (1, "body", "with x the unknown."), (2, "heading", "2 Method"),
             (2, "float", "Figure 4"), (2, "body", "Text.")]
    found = layout.cut_sentences(items)
    assert [(page, name) for page, name, _ in found] == [(1, "Figure 2"), (2, "Figure 3")]
    assert found[0][2].endswith("the sentence runs on")
