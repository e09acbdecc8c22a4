"""Plain-SVG axes for the result scripts (the speeds plot of
how-much-traffic-makes-lower-manhattan-as-slow-as-it-is): one frame with a title, axis labels, ticks and a legend, and the
marks drawn in data coordinates. No plotting library, so the scripts run on the bootstrap's
bare Python."""

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"]


def padded(lo, hi, share=0.08):
    """The range (lo, hi) widened by `share` of its span on each side (a unit if it is empty)."""
    span = (hi - lo) or 1.0
    return lo - share * span, hi + share * span


class Axes:
    """An SVG of `width` × `height` px whose plot area spans `x_range` × `y_range`."""

    def __init__(self, x_range, y_range, title, x_label, y_label,
                 width=720, height=480, margin=70, left=0, top=0, parent=None, canvas=None,
                 right=None):
        """`left`, `top`: where this plot sits on the canvas; `parent`: the Axes whose canvas
        this plot is drawn on (one SVG, several panels); `canvas`: (width, height) of a new
        canvas, this plot's size if None; `right`: the margin right of the plot area (the
        legend goes there when it is wide enough, else inside the area's top right)."""
        self.x0, self.x1 = x_range
        self.y0, self.y1 = y_range
        if self.x1 == self.x0:
            self.x1 = self.x0 + 1
        if self.y1 == self.y0:
            self.y1 = self.y0 + 1
        self.w, self.h, self.m, self.left, self.top = width, height, margin, left, top
        self.right = margin if right is None else right
        canvas_w, canvas_h = canvas or (width, height)
        self.parts = parent.parts if parent else [
            f'<svg xmlns="http://www.w3.org/2000/svg" width="{canvas_w}" height="{canvas_h}" '
            'font-family="sans-serif" font-size="12">',
            f'<rect width="{canvas_w}" height="{canvas_h}" fill="white"/>']
        self.legend_rows = 0
        l, t, w, h, m = left, top, width, height, margin
        self.parts += [
            f'<text x="{l + w / 2}" y="{t + 28}" text-anchor="middle" font-size="14">{title}</text>',
            f'<line x1="{l + m}" y1="{t + h - m}" x2="{l + w - self.right}" y2="{t + h - m}" stroke="black"/>',
            f'<line x1="{l + m}" y1="{t + m}" x2="{l + m}" y2="{t + h - m}" stroke="black"/>',
            f'<text x="{l + (m + w - self.right) / 2}" y="{t + h - 25}" text-anchor="middle">{x_label}</text>',
            f'<text x="{l + 18}" y="{t + h / 2}" text-anchor="middle" '
            f'transform="rotate(-90 {l + 18} {t + h / 2})">{y_label}</text>']

    def sx(self, x):
        return self.left + self.m + (x - self.x0) / (self.x1 - self.x0) * (self.w - self.m - self.right)

    def sy(self, y):
        return self.top + self.h - self.m - (y - self.y0) / (self.y1 - self.y0) * (self.h - 2 * self.m)

    def x_ticks(self, values, label=lambda v: f"{v:.3f}"):
        for v in values:
            self.parts.append(f'<text x="{self.sx(v):.1f}" y="{self.top + self.h - self.m + 16}" '
                              f'text-anchor="middle">{label(v)}</text>')

    def y_ticks(self, values, label=lambda v: f"{v:.3f}", grid=False):
        for v in values:
            self.parts.append(f'<text x="{self.left + self.m - 6}" y="{self.sy(v) + 4:.1f}" '
                              f'text-anchor="end">{label(v)}</text>')
            if grid:
                self.parts.append(f'<line x1="{self.left + self.m}" y1="{self.sy(v):.1f}" '
                                  f'x2="{self.left + self.w - self.right}" y2="{self.sy(v):.1f}" stroke="#ddd"/>')

    def even_ticks(self, lo, hi, n):
        return [lo + (hi - lo) * i / (n - 1) for i in range(n)]

    def line(self, points, colour, dots=True):
        path = " ".join(f"{self.sx(x):.1f},{self.sy(y):.1f}" for x, y in points)
        self.parts.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"/>')
        if dots:
            for x, y in points:
                self.dot(x, y, colour, radius=3)

    def dot(self, x, y, colour, radius=4, label=None):
        self.parts.append(f'<circle cx="{self.sx(x):.1f}" cy="{self.sy(y):.1f}" r="{radius}" fill="{colour}"/>')
        if label:
            self.parts.append(f'<text x="{self.sx(x) + 7:.1f}" y="{self.sy(y) - 7:.1f}" fill="{colour}">{label}</text>')

    def error_bars(self, x, y, x_lo, x_hi, y_lo, y_hi, colour):
        """The point (x, y)'s intervals: [x_lo, x_hi] at y and [y_lo, y_hi] at x."""
        self.parts += [
            f'<line x1="{self.sx(x_lo):.1f}" y1="{self.sy(y):.1f}" x2="{self.sx(x_hi):.1f}" '
            f'y2="{self.sy(y):.1f}" stroke="{colour}" stroke-opacity="0.5"/>',
            f'<line x1="{self.sx(x):.1f}" y1="{self.sy(y_lo):.1f}" x2="{self.sx(x):.1f}" '
            f'y2="{self.sy(y_hi):.1f}" stroke="{colour}" stroke-opacity="0.5"/>']

    def legend(self, label, colour):
        outside = self.right >= self.m + 100
        x = self.left + self.w - (self.right - 12 if outside else self.m + 150)
        y = self.top + self.m + 18 * self.legend_rows
        self.parts += [f'<rect x="{x}" y="{y - 9}" width="12" height="4" fill="{colour}"/>',
                       f'<text x="{x + 18}" y="{y - 4}">{label}</text>']
        self.legend_rows += 1

    def save(self, path):
        with open(path, "w") as f:
            f.write("\n".join(self.parts + ["</svg>"]) + "\n")
