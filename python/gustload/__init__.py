"""gustload: aircraft normal-acceleration prediction due to vertical gusts.

Buck & Newman, "Aircraft Acceleration Prediction Due to Atmospheric Disturbances with Flight Data
Validation" (J. Aircraft 2006): four linear pitch-plunge gust-response models, the triangle-hold
discretization (Eq. 17) into a difference equation (Eq. 19), simulation against vertical winds,
and comparison with accelerometer records.

Units are the paper's: ft, ft/s, s, slug, rad; loads dn in g. A station d is ft from the centre of
gravity, positive FORWARD; the vertical gust w_g and the load increment dn are positive DOWN.
Arrays are float64 NumPy arrays; results are typed (gustload.results: attributes with units,
to_dict(), to_xarray() for the labelled ones). Bad input raises gustload.InputError (a ValueError)
whose message names the file, line, field or quantity; every number is checked against its
quantity's range (gustload.quantities()), every index against its sequence (IndexError).
Non-fatal findings (a non-oscillatory short period, an unknown directive in a file, a wind made at
another airspeed) are issued as gustload.GustloadWarning (a UserWarning) by the function that finds
them and are also returned in its result's warnings list. See docs/python.md.
"""

from ._gustload import *  # noqa: F401,F403 -- the compiled API
from ._gustload import (GustloadWarning, InputError, InternalError,  # noqa: F401 -- named
                        __version__)
from . import results  # noqa: F401
from .results import (BatchFilesResult, BatchRecord, BatchStatistics,  # noqa: F401
                      BatchSummary, PsdEstimate,
                      CabinEnvelope, CabinEnvelopeResult, CabinHazardResult, CabinSpan,
                      DerivedWind, EdrEstimate, ErrorMetrics, FlightTrace, HazardResult,
                      HazardMapResult, HazardMapZone, HazardRow, PrattWalkerLoad, ReportStudy,
                      ScanAxis, StudyBlock, StudyResult, TunedGustCurve, Forecast,
                      ForecastAlert, ForecastRow, ExceedanceResult, ExceedanceRow,
                      TunedGustResult, TunedGustRow, TurbulenceLoadsResult, TurbulenceLoadsRow,
                      ValidationRow)
