"""One ``APIRouter`` per resource: :mod:`.ops` (health, readiness, metrics), :mod:`.model`
(the model card), :mod:`.grasps` (detection). The outcome store's router is in
``multigrasp.outcomes.api``, the web page's in ``multigrasp.service.ui.routes``."""
