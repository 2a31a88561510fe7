"""Reading the service's ``/metrics`` exposition in the tests and the benchmarks."""

from __future__ import annotations


def metric_sum(text: str, name: str, **labels: str) -> float:
    """The sum of the samples called ``name`` in the exposition ``text`` (a ``/metrics`` body)
    whose labels include ``labels`` (e.g. ``reason="overload"``), over every label set and
    worker; 0 where there are none."""
    from prometheus_client.parser import text_string_to_metric_families

    return sum(
        s.value
        for family in text_string_to_metric_families(text)
        for s in family.samples
        if s.name == name and all(s.labels.get(k) == v for k, v in labels.items())
    )
