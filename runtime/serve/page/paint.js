// stylrun --serve's painting (docs/live.md, "Paint and fit"): in paint mode the mouse paints
// strokes over the image instead of orbiting; "Fit" sends them, with the view they were painted
// over, to POST /fit, where stylfit infers a style that replaces the file (its old text kept as
// STYLE.yaml~), and the page then shows it like any save. window.stylcPaint is what the tests read.
"use strict";

const paint = window.stylcPaint = { fitted: 0, answer: null, error: null, progress: null };
const strokes = document.getElementById("strokes");
const brush = strokes.getContext("2d");
const paintMode = document.getElementById("paint-mode");
const paintColor = document.getElementById("paint-color");
const paintSize = document.getElementById("paint-size");
const fitButton = document.getElementById("paint-fit");
const fitStatus = document.getElementById("fit-status");

// The strokes belong to the view they were painted over: painting holds the camera still, and
// leaving paint mode clears them.
paintMode.onchange = () => {
  strokes.style.pointerEvents = paintMode.checked ? "auto" : "none";
  if (!paintMode.checked) brush.clearRect(0, 0, strokes.width, strokes.height);
};
document.getElementById("paint-clear").onclick = () => brush.clearRect(0, 0, strokes.width, strokes.height);

document.addEventListener("stylc-state", (e) => {
  if (strokes.width !== e.detail.width || strokes.height !== e.detail.height) {
    strokes.width = e.detail.width;
    strokes.height = e.detail.height;
  }
});

let last = null;
strokes.addEventListener("pointerdown", (e) => {
  strokes.setPointerCapture(e.pointerId);
  last = [e.offsetX, e.offsetY];
  dab(last, last);
});
strokes.addEventListener("pointermove", (e) => {
  if (!last) return;
  const next = [e.offsetX, e.offsetY];
  dab(last, next);
  last = next;
});
strokes.addEventListener("pointerup", () => { last = null; });

// Opaque round strokes, no blending with what is under them: each painted pixel says one colour.
function dab(a, b) {
  brush.strokeStyle = paintColor.value;
  brush.lineWidth = Number(paintSize.value);
  brush.lineCap = "round";
  brush.beginPath();
  brush.moveTo(a[0], a[1]);
  brush.lineTo(b[0], b[1]);
  brush.stroke();
}

fitButton.onclick = async () => {
  const live = window.stylcLive, source = window.stylcEdit.source;
  if (!live.state || !source) return;
  fitStatus.textContent = "fitting...";
  const q = query();  // the view the strokes were painted over (live.js)
  q.set("base", source.base);
  // While the fit runs, its stage and the candidates it tries, as stylfit --progress prints them.
  let waiting = true;
  const poll = async () => {
    try {
      const p = await (await fetch("/fit-progress")).json();
      if (waiting && p.running) fitStatus.textContent = paint.progress = "fitting: " + p.stage;
    } catch (e) { /* the answer to /fit says what went wrong */ }
    if (waiting) setTimeout(poll, 500);
  };
  setTimeout(poll, 200);
  try {
    const pixels = brush.getImageData(0, 0, strokes.width, strokes.height).data;
    const res = await fetch("/fit?" + q, { method: "POST", headers: { "Content-Type": "application/octet-stream" }, body: pixels });
    const answer = paint.answer = await res.json();
    if (!res.ok) throw new Error(answer.error);
    paint.fitted += 1;
    paint.error = null;
    fitStatus.textContent = `${live.state.style} replaced by the fitted style (the old text is in ${answer.backup}): ` +
                            answer.summary.join("; ");
    brush.clearRect(0, 0, strokes.width, strokes.height);
  } catch (e) {
    paint.error = String(e.message || e);
    fitStatus.textContent = "not fitted: " + paint.error;
  } finally {
    waiting = false;
  }
};
