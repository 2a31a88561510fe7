"""One ``APIRouter`` per resource: :mod:`.ops` (health, readiness, metrics), :mod:`.model`
(the model card), :mod:`.grasps` (detection), :mod:`.outcomes` (outcome reports and their
summary). The web page's routes are in ``multigrasp.service.ui.routes``."""
