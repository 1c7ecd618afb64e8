// Shared helpers of the report: where the results are, how figures and tables look.
// Every number printed comes from a results.json written by a notebook (its "display" tree holds
// the numbers as formatted strings, see meshlap.results.format_number).

#let figdir = sys.inputs.at("figures", default: "/figures")
#let results(nb) = json(figdir + "/" + nb + "/results.json")

// A figure made by a notebook, with the notebook named in the caption.
#let nbfig(nb, file, caption, width: 100%, label: none) = [
  #figure(
    placement: auto,
    image(figdir + "/" + nb + "/" + file, width: width),
    caption: [#caption #text(fill: luma(90))[(Made by #raw("notebooks/" + nb + ".py").)]],
  ) #label
]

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
