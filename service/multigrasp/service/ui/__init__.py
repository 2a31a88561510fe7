"""The service's web page (``GET /ui/``) and the JSON endpoints it reads.

Why inside the service: a person wiring the service into a cell wants to see the scene and
the ranked hands the service chose, and an operator wants to mark a grasp held or dropped,
without installing anything else. Everything the page needs ships in this package
(``static/``, three.js bundled by ``make ui``): no CDN, no network at run time.

:func:`multigrasp.service.app.create_app` wires the pieces: :mod:`.routes` (the endpoints),
:mod:`.recent` (the recent-requests buffer, a subscriber of answered requests),
:mod:`.stats` (the health summary) and :mod:`.settings` (``settings.ui``).
"""
