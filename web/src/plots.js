// A time plot on a 2-D canvas: one or more lines of a Series from the run's start to the
// cursor, over [0, end] s, with an optional limit drawn as a dashed line.

const kColors = ["#ff9f1c", "#3ddc84", "#4cc9f0", "#f72585", "#b5179e", "#ffd166", "#8ecae6", "#e9edf5"];

const niceMax = (v) => {
  if (!(v > 0)) return 1;
  const p = 10 ** Math.floor(Math.log10(v));
  return [1, 2, 5, 10].map((m) => m * p).find((m) => m >= v);
};

export class Plot {
  // `limit`: a value drawn dashed (a joint limit's 100 %), or null.
  constructor(canvas, title, limit = null) {
    this.canvas = canvas;
    this.title = title;
    this.limit = limit;
  }

  draw(series, index, end) {
    const c = this.canvas;
    const w = c.clientWidth;
    const h = c.clientHeight;
    if (c.width !== w * devicePixelRatio || c.height !== h * devicePixelRatio) {
      c.width = w * devicePixelRatio;
      c.height = h * devicePixelRatio;
    }
    const g = c.getContext("2d");
    g.setTransform(devicePixelRatio, 0, 0, devicePixelRatio, 0, 0);
    g.fillStyle = "#14171e";
    g.fillRect(0, 0, w, h);
    let top = this.limit ?? 0;
    for (const line of series.y) for (let i = 0; i <= index; i++) if (line[i] > top) top = line[i];
    top = niceMax(top * 1.05);
    const left = 44;
    const right = w - 8;
    const y0 = h - 18;
    const y1 = 20;
    const tEnd = Math.max(end, 1e-3);
    const X = (t) => left + ((right - left) * t) / tEnd;
    const Y = (v) => y0 - ((y0 - y1) * v) / top;
    g.strokeStyle = "#3b4252";
    g.strokeRect(left, y1, right - left, y0 - y1);
    g.fillStyle = "#c9d1e0";
    g.font = "12px sans-serif";
    g.fillText(this.title, left, 14);
    g.fillText(String(Number(top.toPrecision(3))), 2, y1 + 10);
    g.fillText("0", 30, y0);
    g.fillText(`${tEnd.toFixed(1)} s`, right - 40, h - 4);
    if (this.limit !== null) {
      g.setLineDash([4, 4]);
      g.strokeStyle = "#e63946";
      g.beginPath();
      g.moveTo(left, Y(this.limit));
      g.lineTo(right, Y(this.limit));
      g.stroke();
      g.setLineDash([]);
    }
    // At most about two samples per pixel column: a long run stays cheap to draw.
    const stride = Math.max(1, Math.floor((index + 1) / (2 * (right - left))));
    series.y.forEach((line, l) => {
      g.strokeStyle = kColors[l % kColors.length];
      g.beginPath();
      for (let i = 0; i <= index; i += stride) {
        if (i === 0) g.moveTo(X(series.t[i]), Y(line[i]));
        else g.lineTo(X(series.t[i]), Y(line[i]));
      }
      g.stroke();
    });
  }
}
