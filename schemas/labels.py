"""The occupant-confidence labels, in their order (best first), and the one colour of each.

Every stage names the labels from here: the questionnaire's cut of the score, the classifiers'
classes, the planner evaluation's per-point counts, the report's figures and the recordings.
"""

from __future__ import annotations

LABELS = ("good", "normal", "poor")
#: A point of a path outside the classifier's training domain only because its manoeuvre so far
#: is gentler than the training runs in some lateral index: the classifier cannot rate it, but
#: raising those indices to the typical training run's at its speed would bring it inside
#: (:func:`models.domain.gentler_excess`). It gets no label.
GENTLER_THAN_DOMAIN = "gentler_than_domain"
#: A point of a path outside the training domain otherwise (harsher than every training run in
#: some index, at a speed outside the training range, or an unseen mix): it gets no label.
OUT_OF_DOMAIN = "out_of_domain"
#: What a point of an executed path is counted as: one of the labels, or one of the two ways out of the domain.
POINT_CATEGORIES = (*LABELS, GENTLER_THAN_DOMAIN, OUT_OF_DOMAIN)

#: Each category's colour (hex RGB), for the report's figures and the recordings alike.
LABEL_COLOURS = {"good": "#2ca02c", "normal": "#ffbf00", "poor": "#d62728", GENTLER_THAN_DOMAIN: "#c5b0d5", OUT_OF_DOMAIN: "#6e6e6e"}


def label_rgb(label: str) -> tuple[int, int, int]:
    """A label's colour as RGB bytes."""
    code = LABEL_COLOURS[label].lstrip("#")
    return tuple(int(code[i : i + 2], 16) for i in (0, 2, 4))
