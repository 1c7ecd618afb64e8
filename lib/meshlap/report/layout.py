"""The report's layout rules, checked on the built PDF as a reader meets it.

:func:`check_pdf` reads a PDF (with pypdf) and returns one line per broken rule:

- every figure fits the text block (width and height, from its transformation on the page);
- the smallest label of every figure prints at 7 pt or more: figures written by
  :mod:`meshlap.report.figures` record their dpi and smallest font in the PNG, and the image's
  printed width gives the scale (matched to the PNG by its pixel size);
- no figure (image or caption) or table comes after the bibliography;
- figures are numbered in the order the text first cites them, and each sits within one page of
  that first citation;
- no page but the last leaves more than a fifth of its text block empty at the bottom;
- no sentence built from numbers repeats a value ("between 38 and 38", "from 0.1 to 0.1",
  "0.146 and 0.146");
- with ``sentence_cuts=True``, no float cuts a sentence (:func:`cut_sentences`): the body text
  just before a figure or table, in reading order (above it on its page, or at the end of the
  page before when the float opens its page), ends a sentence, so the reader never meets a
  float mid-sentence. Not yet a rule of the report's build (the command line prints these as
  notes without failing) until every section places its floats so.

and, in the Typst sources (:func:`swallowed_semicolons`), that no embedded expression is followed
by a bare semicolon: Typst ends the expression there and drops the ``;`` from the text
(``#D.n; so`` prints "12 so"), so a sentence loses its punctuation without any error.

``python -m meshlap.report.layout report/report.pdf figures`` prints the problems (of the PDF, and
of the sources in the repository's ``report/``) and exits 1 if there are any. Sections added later
inherit the rules by being in the same PDF and the same folder.
"""

from __future__ import annotations

import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path

__all__ = ["Placed", "check_pdf", "check_sources", "cut_sentences", "duplicate_phrases",
           "placed_images", "reading_order", "sentence_cut_lines", "swallowed_semicolons",
           "MIN_FONT_PT"]

MIN_FONT_PT = 7.0
MAX_EMPTY = 0.2  # the share of a page's text block that may stay empty at its bottom
CM = 72.0 / 2.54  # points per centimetre

# A number as the report prints it: digits, a decimal point, a typographic minus, ×10 and
# superscript exponents.
_NUMBER = r"[\-\u2212]?\d+(?:[.,]\d+)*(?:\u00d710[\u207b\u2070-\u2079\u00b9\u00b2\u00b3]+)?%?"
_DUPLICATE = re.compile(rf"(?<![\w.])({_NUMBER})\s*(?:and|to|–)\s*({_NUMBER})(?!\w|[.,]\d)")


@dataclass(frozen=True)
class Placed:
    """An image drawn on a page: its page (0-based), size in points and in pixels."""

    page: int
    width_pt: float
    height_pt: float
    width_px: int
    height_px: int
    bottom_pt: float = 0.0


def placed_images(reader):
    """Every image XObject drawn in the PDF, with the size its transformation gives it."""
    out = []
    for k, page in enumerate(reader.pages):
        xobjects = page.get("/Resources", {}).get("/XObject", {}) or {}
        sizes = {}
        for name, ref in xobjects.items():
            obj = ref.get_object()
            if obj.get("/Subtype") == "/Image":
                sizes[name] = (int(obj["/Width"]), int(obj["/Height"]))
        if not sizes:
            continue
        stack, ctm = [], [1.0, 0.0, 0.0, 1.0, 0.0, 0.0]
        from pypdf.generic import ContentStream

        content = ContentStream(page.get_contents(), reader)
        for operands, op in content.operations:
            if op == b"q":
                stack.append(list(ctm))
            elif op == b"Q":
                ctm = stack.pop() if stack else [1.0, 0.0, 0.0, 1.0, 0.0, 0.0]
            elif op == b"cm":
                a, b, c, d, e, f = (float(x) for x in operands)
                A, B, C, D, E, F = ctm
                ctm = [a * A + b * C, a * B + b * D, c * A + d * C, c * B + d * D,
                       e * A + f * C + E, e * B + f * D + F]
            elif op == b"Do" and operands and operands[0] in sizes:
                w_px, h_px = sizes[operands[0]]
                out.append(Placed(k, math.hypot(ctm[0], ctm[1]), math.hypot(ctm[2], ctm[3]),
                                  w_px, h_px, min(ctm[5], ctm[5] + ctm[3])))
    return out


def _png_fonts(figures_dir):
    """{(width, height): (font_px, names)} for the PNGs that record their fonts: the smallest
    font in pixels, ``min_font_pt * dpi / 72`` (worst case over PNGs of one pixel size)."""
    from PIL import Image

    from meshlap.report.figures import PNG_DPI_KEY, PNG_FONT_KEY

    table = {}
    for path in sorted(Path(figures_dir).glob("*/*.png")):
        with Image.open(path) as img:
            meta = getattr(img, "text", {}) or {}
            size = img.size
        if PNG_FONT_KEY in meta and PNG_DPI_KEY in meta:
            font_px = float(meta[PNG_FONT_KEY]) * float(meta[PNG_DPI_KEY]) / 72.0
            old, names = table.get(size, (math.inf, []))
            table[size] = (min(old, font_px), names + [f"{path.parent.name}/{path.name}"])
    return table


def _lowest_content(page, images, k, *, above):
    """The lowest y (points from the page's bottom) of any text or image on page ``k`` above
    ``above`` (so the page number in the bottom margin does not count), or None."""
    ys = []

    def visit(text, cm, tm, _font, _size):
        if text.strip():
            ys.append(tm[5] * cm[3] + tm[4] * cm[1] + cm[5])

    page.extract_text(visitor_text=visit)
    ys = [y for y in ys if y > above]
    ys += [im.bottom_pt for im in images if im.page == k]
    return min(ys) if ys else None


_CAPTION = re.compile(r"^(Figure|Table)\s(\d+):")
_SENTENCE_END = re.compile(r"[.:!?][)\]\"\u201d\u2019]*$")
_EQ_NUMBER = re.compile(r"\s*\(\d+\)$")


def _page_lines(page, *, above, body_pt):
    """The text lines of a page above ``above`` (points from the bottom), top to bottom:
    ``(y, text, largest font size)``, fragments within 1.5 pt of height joined left to right."""
    frags = []

    def visit(text, cm, tm, _font, size):
        if text.strip():
            y = tm[5] * cm[3] + tm[4] * cm[1] + cm[5]
            x = tm[4] * cm[0] + tm[5] * cm[2] + cm[4]
            frags.append((y, x, abs(size * (tm[3] or 1) * (cm[3] or 1)), text))

    page.extract_text(visitor_text=visit)
    lines = []
    for y, x, size, text in sorted((f for f in frags if f[0] > above), key=lambda f: -f[0]):
        # a sub- or superscript sits a little off its line: join it to a body-size line near it
        if lines and abs(lines[-1][0] - y) <= (1.5 if size >= body_pt - 0.1 else 4.0):
            lines[-1][1].append((x, text))
            lines[-1][2] = max(lines[-1][2], size)
        else:
            lines.append([y, [(x, text)], size])
    return [(y, "".join(t for _, t in sorted(parts)).strip(), size) for y, parts, size in lines]


def _body_size(reader, above):
    """The font size most of the document's characters are set in (its body text)."""
    counts = {}

    def visit(text, cm, tm, _font, size):
        y = tm[5] * cm[3] + tm[4] * cm[1] + cm[5]
        if text.strip() and y > above:
            key = round(abs(size * (tm[3] or 1) * (cm[3] or 1)), 1)
            counts[key] = counts.get(key, 0) + len(text.strip())

    for page in reader.pages:
        page.extract_text(visitor_text=visit)
    return max(counts, key=counts.get) if counts else 10.0


def reading_order(reader, images, *, margins_cm=(2.2, 2.4)):
    """The document as a reader meets it: ``(page, kind, text)`` items, top to bottom, page by
    page, where ``kind`` is "body" (a line of text at the body size, the size most characters
    have), "heading" (larger) or "float" (a figure or table: its image and caption, or its
    small-type rows and caption, as one item whose text names it, "Figure 3"). Pages up to a
    "Contents" page (the cover) and from the bibliography on are left out."""
    bottom = 0.8 * margins_cm[1] * CM  # a caption's last line may sit on the margin itself
    body_pt = _body_size(reader, bottom)
    items, started = [], not any("Contents" in (p.extract_text() or "") for p in reader.pages[:1])
    for k, page in enumerate(reader.pages):
        lines = _page_lines(page, above=bottom, body_pt=body_pt)
        texts = [t for _, t, _ in lines]
        if any(re.fullmatch(r"(Bibliography|References)", t) for t in texts):
            break
        if not started:
            started = not any(t == "Contents" for t in texts)
            if not started:
                continue
        # images and small-type lines, grouped into vertical runs; a run holding a caption is
        # a float, any other small line (a line of code, say) stays text
        marks = [(y, "small" if size < body_pt - 0.1 or _CAPTION.match(t) else "heading"
                  if size > body_pt + 0.6 else "body", t) for y, t, size in lines]
        marks += [(im.bottom_pt + im.height_pt, "image", "") for im in images if im.page == k]
        marks.sort(key=lambda m: -m[0])
        run = []
        for _, kind, text in marks + [(None, "end", "")]:
            if kind in ("small", "image"):
                run.append((kind, text))
                continue
            captions = [_CAPTION.match(t) for what, t in run if what == "small"]
            names = [f"{c.group(1)} {c.group(2)}" for c in captions if c]
            if names or any(what == "image" for what, _ in run):
                items.append((k, "float", ", ".join(names) or "an image"))
            else:
                items.extend((k, "body", t) for _, t in run)
            run = []
            if kind != "end":
                items.append((k, kind, text))
    return items


def cut_sentences(items):
    """``(page, float, words)`` for every float that a sentence runs through: the body line
    just before it (in reading order, so on the page before when the float opens its page)
    does not end a sentence, and the text after it continues that sentence.

    A line ends a sentence when its last character is ``.``, ``:``, ``!`` or ``?`` (a closing
    bracket or quote may follow; a display equation's number "(9)" is ignored); a heading ends
    one too. ``items`` come from :func:`reading_order`.

    Examples
    --------
    >>> cut_sentences([(0, "body", "the last column gives the"), (0, "float", "Figure 4"),
    ...                (1, "body", "Pearson correlation.")])
    [(1, 'Figure 4', '…the last column gives the')]
    >>> cut_sentences([(0, "body", "ends here."), (1, "float", "Table 3"), (1, "body", "Next")])
    []
    """
    found = []
    for n, (page, kind, text) in enumerate(items):
        if kind != "float":
            continue
        before = next((it for it in reversed(items[:n]) if it[1] != "float"), None)
        after = next((it for it in items[n + 1:] if it[1] != "float"), None)
        if before is None or after is None or before[1] == "heading" or after[1] == "heading":
            continue
        words = _EQ_NUMBER.sub("", before[2])
        if not _SENTENCE_END.search(words):
            found.append((page + 1, text, "\u2026" + " ".join(words.split()[-6:])))
    return found


def duplicate_phrases(text):
    """Phrases in ``text`` that join two equal numbers ("between 38 and 38", "0.1 to 0.1")."""
    flat = " ".join(text.split())
    return [m.group(0) for m in _DUPLICATE.finditer(flat) if m.group(1) == m.group(2)]


#: Keywords after ``#`` that start a statement, whose ``;`` ends it on purpose (``#let x = 1;``).
_STATEMENTS = {"let", "set", "show", "import", "include", "if", "for", "while", "return",
               "break", "continue", "context"}
_IDENT = re.compile(r"[A-Za-z_][\w-]*")
_CLOSE = {"(": ")", "[": "]", "{": "}"}


def _balanced(text, i):
    """The index after the bracket group opening at ``text[i]`` (strings skipped), or None."""
    stack, k = [_CLOSE[text[i]]], i + 1
    while k < len(text) and stack:
        c = text[k]
        if c == '"':  # a string: skip to its closing quote
            k += 1
            while k < len(text) and text[k] != '"':
                k += 2 if text[k] == "\\" else 1
        elif c in _CLOSE:
            stack.append(_CLOSE[c])
        elif c == stack[-1]:
            stack.pop()
        k += 1
    return k if not stack else None


def _strip_comments_and_raw(text):
    """``text`` with ``// ...`` comments and ```raw``` spans blanked (same length, same lines)."""
    blank = lambda m: re.sub(r"[^\n]", " ", m.group(0))  # noqa: E731
    text = re.sub(r"```.*?```|`[^`\n]*`", blank, text, flags=re.S)
    return re.sub(r"(?<![:\\])//[^\n]*", blank, text)


def swallowed_semicolons(text):
    """``(line, snippet)`` for every embedded expression that a bare ``;`` follows.

    In Typst markup ``#name;``, ``#a.b;``, ``#f(x);`` and even ``#(x);`` all end the expression
    at the semicolon and drop it from the output ("#D.n; so" prints "12 so"); ``#D.n\\;``
    keeps it. Statements (``#let``, ``#set``, ``#if`` ...) are not expressions to print and are
    left alone, as are comments and raw text.

    Examples
    --------
    >>> swallowed_semicolons("at most #D.k; otherwise")
    [(1, '#D.k;')]
    >>> swallowed_semicolons("at most #D.k\\; otherwise, #let x = 1; #f(a, [b;]), #(x)")
    []
    """
    text = _strip_comments_and_raw(text)
    found = []
    for m in re.finditer(r"(?<!\\)#", text):
        i = m.end()
        word = _IDENT.match(text, i)
        if word is not None:
            if word.group(0) in _STATEMENTS:
                continue
            i = word.end()
        elif i >= len(text) or text[i] not in "([":
            continue
        while i < len(text):  # field accesses, calls and trailing content blocks
            if text[i] == "." and (field := _IDENT.match(text, i + 1)) is not None:
                i = field.end()
            elif text[i] in "([":
                end = _balanced(text, i)
                if end is None:
                    break
                i = end
            else:
                break
        if i < len(text) and text[i] == ";":
            found.append((text.count("\n", 0, m.start()) + 1, text[m.start() : i + 1]))
    return found


def check_sources(paths):
    """One line per swallowed semicolon (:func:`swallowed_semicolons`) in the Typst files."""
    problems = []
    for path in paths:
        path = Path(path)
        for line, snippet in swallowed_semicolons(path.read_text(encoding="utf-8")):
            problems.append(f"{path.name}:{line}: {snippet!r} drops its ';' from the text: "
                            "write it as \\; after the expression")
    return problems


def _report_sources():
    """The report's Typst files in this repository (none when the package is installed alone)."""
    root = Path(__file__).resolve().parents[3] / "report"
    return sorted(root.glob("*.typ")) + sorted(root.glob("sections/*.typ"))


def check_pdf(pdf, *, figures_dir=None, margins_cm=(2.2, 2.4), min_font_pt=MIN_FONT_PT,
              sentence_cuts=False):
    """The layout problems of a built report, one readable line each (empty when all is well).

    Parameters
    ----------
    pdf : path-like
    figures_dir : path-like, optional
        The figures folder the report was built from (``figures/NN_name/*.png``); without it the
        font sizes are not checked.
    margins_cm : (x, y)
        The page margins of report.typ, in centimetres: the text block is the page less them.
    sentence_cuts : bool
        Also report every float that cuts a sentence (:func:`cut_sentences`).
    """
    from pypdf import PdfReader

    reader = PdfReader(str(pdf))
    problems = []
    texts = [page.extract_text() or "" for page in reader.pages]
    box = reader.pages[0].mediabox
    block_w = float(box.width) - 2 * margins_cm[0] * CM
    block_h = float(box.height) - 2 * margins_cm[1] * CM
    images = placed_images(reader)
    fonts = _png_fonts(figures_dir) if figures_dir is not None else {}
    for im in images:
        where = f"page {im.page + 1}: a {im.width_px}x{im.height_px} image"
        if im.width_pt > block_w + 1 or im.height_pt > block_h + 1:
            problems.append(f"{where} is {im.width_pt / CM:.1f}x{im.height_pt / CM:.1f} cm, "
                            f"larger than the text block {block_w / CM:.1f}x{block_h / CM:.1f} cm")
        if (im.width_px, im.height_px) in fonts:
            font_px, names = fonts[(im.width_px, im.height_px)]
            printed = font_px * im.width_pt / im.width_px  # the image's points per pixel
            if printed < min_font_pt - 0.05:
                problems.append(f"{where} ({', '.join(names)}) prints its smallest label at "
                                f"{printed:.1f} pt, under {min_font_pt:g} pt")

    heading = re.compile(r"^\s*(Bibliography|References)\s*$", re.M)
    bib_page = next((k for k, t in enumerate(texts) if heading.search(t)), None)
    if bib_page is not None:
        # Pages after the one the bibliography starts on (text order within a page follows the
        # content stream, where floats may come last, so the heading's own page is not judged).
        late = range(bib_page + 1, len(texts))
        if any(im.page in late for im in images) or any(
                re.search(r"(?:Figure|Table)\s\d+:", texts[k]) for k in late):
            problems.append(f"a figure or table comes after the bibliography (page {bib_page + 1})")

    caption_page, first_cite = {}, {}
    for k, t in enumerate(texts):
        flat = " ".join(t.split())
        for m in re.finditer(r"Figure (\d+)(:?)", flat):
            n = int(m.group(1))
            if m.group(2):
                caption_page.setdefault(n, k)
            else:
                first_cite.setdefault(n, (k, m.start()))
    order = sorted(first_cite, key=lambda n: first_cite[n])
    if order != sorted(order):
        problems.append(f"figures are first cited in the order {order}, not by their numbers")
    for n, page in sorted(caption_page.items()):
        if n in first_cite and abs(page - first_cite[n][0]) > 1:
            problems.append(f"Figure {n} is on page {page + 1}, first cited on page "
                            f"{first_cite[n][0] + 1}")

    bottom_margin = margins_cm[1] * CM
    for k in range(len(texts) - 1):  # the last page may end where the text ends
        low = _lowest_content(reader.pages[k], images, k, above=bottom_margin)
        empty = (low - bottom_margin) / block_h if low is not None else 1.0
        if empty > MAX_EMPTY:
            problems.append(f"page {k + 1} is {100 * empty:.0f} % blank at the bottom")

    if sentence_cuts:
        problems += sentence_cut_lines(reader, images=images, margins_cm=margins_cm)

    for phrase in duplicate_phrases("\n".join(texts)):
        problems.append(f"the text says {phrase!r}: say an equal value once")
    return problems


def sentence_cut_lines(reader, *, images=None, margins_cm=(2.2, 2.4)):
    """One readable line per float that cuts a sentence (see :func:`cut_sentences`)."""
    images = placed_images(reader) if images is None else images
    return [f"page {page}: {name} cuts a sentence ('{words}' goes on after it): place it at "
            "a paragraph's end" for page, name, words
            in cut_sentences(reading_order(reader, images, margins_cm=margins_cm))]


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    if not 1 <= len(args) <= 2:
        print("usage: python -m meshlap.report.layout REPORT.pdf [FIGURES_DIR]", file=sys.stderr)
        return 2
    problems = check_pdf(args[0], figures_dir=args[1] if len(args) > 1 else None)
    problems += check_sources(_report_sources())
    for p in problems:
        print(p)
    from pypdf import PdfReader

    for line in sentence_cut_lines(PdfReader(str(args[0]))):  # notes, not yet a rule
        print(f"note: {line}")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
