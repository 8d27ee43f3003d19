//! plotters' SVG backend with dash patterns, which it lacks (its dashed series are cut
//! into many short lines). Every call passes through to it; the polylines drawn while a
//! pattern is set are remembered, and [`Dashes::apply`] writes their `stroke-dasharray`
//! into the finished document. plotters' SVG backend writes exactly one `<polyline>` per
//! visible `draw_path`, which is what lets the two be matched in order.

use plotters::prelude::{DrawingBackend, SVGBackend};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};
use std::cell::RefCell;
use std::rc::Rc;

/// The dash pattern in force, and the pattern of every polyline drawn so far.
#[derive(Debug, Default)]
pub struct Dashes {
    current: Option<String>,
    drawn: Vec<Option<String>>,
}

/// A handle on the dashes of one drawing, shared by the backend and the drawing code.
pub type SharedDashes = Rc<RefCell<Dashes>>;

impl Dashes {
    /// Sets the pattern (on/off lengths in pixels) of the polylines drawn from now on;
    /// an empty pattern draws them solid.
    pub fn set(shared: &SharedDashes, pattern: &[f64]) {
        shared.borrow_mut().current = (!pattern.is_empty()).then(|| {
            pattern
                .iter()
                .map(|v| format!("{:.1}", v.max(0.5)))
                .collect::<Vec<_>>()
                .join(" ")
        });
    }

    /// The document with each dashed polyline's `stroke-dasharray`. If the polylines do
    /// not match what was drawn (a changed backend), the document is left solid.
    pub fn apply(&self, svg: &str) -> String {
        let parts: Vec<&str> = svg.split("<polyline ").collect();
        if parts.len() != self.drawn.len() + 1 {
            return svg.to_string();
        }
        let mut out = String::with_capacity(svg.len() + 64 * self.drawn.len());
        out.push_str(parts[0]);
        for (part, dash) in parts[1..].iter().zip(&self.drawn) {
            out.push_str("<polyline ");
            if let Some(dash) = dash {
                out.push_str(&format!("stroke-dasharray=\"{dash}\" "));
            }
            out.push_str(part);
        }
        out
    }
}

/// The SVG backend, remembering the dash of each polyline it draws.
pub struct DashedSvg<'a> {
    inner: SVGBackend<'a>,
    dashes: SharedDashes,
}

impl<'a> DashedSvg<'a> {
    pub fn new(inner: SVGBackend<'a>, dashes: SharedDashes) -> Self {
        Self { inner, dashes }
    }
}

type Result<E> = std::result::Result<(), DrawingErrorKind<E>>;

impl DrawingBackend for DashedSvg<'_> {
    type ErrorType = <SVGBackend<'static> as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<Self::ErrorType> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<Self::ErrorType> {
        self.inner.present()
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<Self::ErrorType> {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<Self::ErrorType> {
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<Self::ErrorType> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<Self::ErrorType> {
        // the SVG backend draws nothing for a transparent path
        if style.color().alpha != 0.0 {
            let mut dashes = self.dashes.borrow_mut();
            let current = dashes.current.clone();
            dashes.drawn.push(current);
        }
        self.inner.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<Self::ErrorType> {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<Self::ErrorType> {
        self.inner.fill_polygon(vert, style)
    }

    fn draw_text<T: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &T,
        pos: BackendCoord,
    ) -> Result<Self::ErrorType> {
        self.inner.draw_text(text, style, pos)
    }

    fn estimate_text_size<T: BackendTextStyle>(
        &self,
        text: &str,
        style: &T,
    ) -> std::result::Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        self.inner.estimate_text_size(text, style)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<Self::ErrorType> {
        self.inner.blit_bitmap(pos, size, src)
    }
}
