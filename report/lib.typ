// Shared helpers of the report: where the results are, how figures and tables look.
// Every number printed comes from a results.json written by a notebook (its "display" tree holds
// the numbers as formatted strings, see meshlap.results.format_number).

#let figdir = sys.inputs.at("figures", default: "/figures")
#let results(nb) = json(figdir + "/" + nb + "/results.json")

// A figure made by a notebook, with the notebook named in the caption.
// Layout rules every section follows (checked on the PDF by meshlap.report.layout, run by the
// pipeline test): put the #nbfig call right after the paragraph that first cites the figure, cite
// figures in their number order, keep a figure under about half a page (one row of four panels
// per 4 cm of height: choose fewer meshes or views rather than a taller figure), name the
// colour scale in the caption (#scale-note); report.typ flushes pending floats before the
// bibliography (#place.flush()), so no figure can land after it.
// `width` is a share of the text block (16.6 cm); a field_figure PNG prints its smallest label
// at 7 pt or more at 100 % with four panels a row — narrower widths need fewer columns.
#let nbfig(nb, file, caption, width: 100%, label: none, placement: auto) = [
  #figure(
    placement: placement,
    image(figdir + "/" + nb + "/" + file, width: width),
    caption: [#caption #text(fill: luma(90))[(Made by #raw("notebooks/" + nb + ".py").)]],
  ) #label
]

// The attribution line of a figure, for a table's caption too.
#let made-by(nb) = text(fill: luma(90))[(Made by #raw("notebooks/" + nb + ".py").)]

// Find the row of a list of dicts by its "name" key.
#let by-name(rows, name) = rows.find(r => r.name == name)

// A compact table style.
// Numbers right-aligned by default; pass align: left for tables of words.
#let tbl(columns, header, align: auto, ..cells) = table(
  columns: columns,
  stroke: none,
  align: if align == auto { (x, y) => if x == 0 { left } else { right } } else { align },
  table.hline(),
  table.header(..header.map(h => text(weight: "bold", h))),
  table.hline(stroke: 0.5pt),
  ..cells,
  table.hline(),
)

// Sentences built from numbers, as a person writes them: an equal pair is said once.
// The numbers are the display strings of results.json, so "equal" means "printed the same".
// #span(lo, hi): "between 0.2 and 0.4", or "at 0.3" when both print as 0.3.
#let span(lo, hi, same: "at") = if lo == hi [#same #lo] else [between #lo and #hi]
// #fromto(a, b): "from 0.2 to 0.4", or "0.3 throughout".
#let fromto(a, b) = if a == b [#a throughout] else [from #a to #b]
// #upto(lo, hi): "0.2 to 0.4", or "0.3" when both print as 0.3.
#let upto(lo, hi) = if lo == hi [#lo] else [#lo to #hi]
// #pair(a, b): "0.1 and 0.2", or "0.146 each" (write "give #pair(x, y)").
#let pair(a, b, each: "each") = if a == b [#a #each] else [#a and #b]
// A list of names as a sentence: "a", "a and b", "a, b and c".
#let names(xs) = if xs.len() <= 1 { xs.join("") } else { xs.slice(0, -1).join(", ") + " and " + xs.last() }
// The colour-scale words a caption uses (the footer line of every field_figure says the same).
#let scale-note = (
  linear: [linear colour scale],
  log: [logarithmic colour scale],
  asinh: [asinh colour scale (linear near zero, logarithmic in the tails)],
)
