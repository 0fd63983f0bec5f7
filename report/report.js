// gustload report: wires the JSON written by `gustload report` (#gustload-data) into uPlot charts
// and HTML tables. All drawing is uPlot's; this file only builds its options and data arrays and
// adds wheel zoom, pan and linked time axes through uPlot's public API (setScale, posToVal).
//
// window.gustloadReport describes what was rendered, for the headless-browser test:
//   { ready, plots: [{id, kind, station, traces, points, width, height}], tables, errors }
// (kind: wind, load, cabin, frequency, and with the spectra section exceedance and psd)
(function () {
  'use strict';

  const status = { ready: false, plots: [], tables: 0, errors: [] };
  const chartsById = {};
  // The x range a chart shows now, [min, max] (for the browser test of zoom and linked axes).
  status.xRange = (id) => [chartsById[id].scales.x.min, chartsById[id].scales.x.max];
  // Whether a chart's axes are logarithmic (uPlot's distr 3), for the browser test.
  status.xDistr = (id) => chartsById[id].scales.x.distr;
  status.yDistr = (id) => chartsById[id].scales.y.distr;
  window.gustloadReport = status;
  window.addEventListener('error', (e) => status.errors.push(String(e.message || e)));

  // Colour per model spec (request order), readable in colour and distinguishable by dash in grey.
  const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2',
                   '#17becf', '#7f7f7f', '#bcbd22'];
  const DASHES = [[], [8, 4], [2, 3], [10, 3, 2, 3], [4, 4], [12, 6], [1, 2]];
  const FLIGHT_COLOUR = '#000000';
  const WIND_COLOUR = '#4a6f8a';

  const data = JSON.parse(document.getElementById('gustload-data').textContent);
  const timeCharts = [];
  const frequencyCharts = [];
  const cabinCharts = [];
  const spectraCharts = [];
  let syncingScale = false;

  function el(tag, attrs, text) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) node.setAttribute(k, v);
    if (text !== undefined) node.textContent = text;
    return node;
  }

  function fixed(digits, unit) {
    return (u, v) => (v == null || !isFinite(v) ? '\u2013' : v.toFixed(digits) + (unit || ''));
  }
  function precise(digits) {
    return (u, v) => (v == null || !isFinite(v) ? '\u2013' : Number(v).toPrecision(digits));
  }

  // Log-axis ticks: decades only, plainly written (1e-4 rather than a locale's rounded 0).
  function decadeLabels(u, vals) {
    return vals.map((v) => {
      if (v == null || !(v > 0)) return '';
      const e = Math.log10(v);
      if (Math.abs(e - Math.round(e)) > 1e-9) return '';
      return v >= 1e-3 && v < 1e5 ? String(+v.toPrecision(1)) : '1e' + Math.round(e);
    });
  }

  // Wheel zoom about the cursor and pan by shift-drag or middle-drag, on the x scale. Pixel
  // arithmetic through posToVal works for linear and logarithmic scales alike.
  function navigation(group) {
    function clampToData(u, min, max) {
      const xs = u.data[0];
      const lo = xs[0];
      const hi = xs[xs.length - 1];
      if (!(hi > lo)) return { min, max };
      const span = max - min;
      if (u.scales.x.distr !== 3 && span >= hi - lo) return { min: lo, max: hi };
      if (u.scales.x.distr === 3 && min <= lo && max >= hi) return { min: lo, max: hi };
      if (min < lo) { max += lo - min; min = lo; }
      if (max > hi) { min -= max - hi; max = hi; }
      return { min: Math.max(min, lo), max: Math.min(max, hi) };
    }
    return {
      hooks: {
        ready: (u) => {
          const over = u.over;
          over.addEventListener('wheel', (e) => {
            e.preventDefault();
            const width = over.clientWidth;
            const left = e.clientX - over.getBoundingClientRect().left;
            const factor = e.deltaY < 0 ? 0.8 : 1.25;
            const min = u.posToVal(left - left * factor, 'x');
            const max = u.posToVal(left + (width - left) * factor, 'x');
            if (isFinite(min) && isFinite(max) && max > min) u.setScale('x', clampToData(u, min, max));
          }, { passive: false });
          over.addEventListener('mousedown', (e) => {
            if (!(e.shiftKey || e.button === 1)) return;
            e.preventDefault();
            const width = over.clientWidth;
            const x0 = e.clientX;
            const start = { min: u.scales.x.min, max: u.scales.x.max };
            const startMinPos = u.valToPos(start.min, 'x');
            const move = (m) => {
              const dx = m.clientX - x0;
              const min = u.posToVal(startMinPos - dx, 'x');
              const max = u.posToVal(startMinPos + width - dx, 'x');
              if (isFinite(min) && isFinite(max) && max > min) u.setScale('x', clampToData(u, min, max));
            };
            const up = () => {
              window.removeEventListener('mousemove', move);
              window.removeEventListener('mouseup', up);
            };
            window.addEventListener('mousemove', move);
            window.addEventListener('mouseup', up);
          });
        },
        setScale: [(u, key) => {
          if (key !== 'x' || syncingScale || !group.linked()) return;
          syncingScale = true;
          try {
            for (const other of group.charts) {
              if (other !== u) other.setScale('x', { min: u.scales.x.min, max: u.scales.x.max });
            }
          } finally {
            syncingScale = false;
          }
        }],
      },
    };
  }

  // uPlot's own drag-to-zoom, except when the user is panning (shift or middle button).
  const cursorBind = {
    mousedown: (u, targ, handler) => (e) => {
      if (e.shiftKey || e.button === 1) return null;
      return handler(e);
    },
  };

  function chartWidth(container) {
    return Math.max(360, Math.floor(container.clientWidth || document.body.clientWidth || 900) - 8);
  }

  function addChart(container, spec) {
    const box = el('div', { class: 'plot', id: spec.id });
    container.appendChild(box);
    const opts = {
      title: spec.title,
      width: chartWidth(container),
      height: spec.height || 340,
      cursor: {
        bind: cursorBind,
        drag: { x: true, y: false, setScale: true },
        sync: { key: spec.syncKey, setSeries: false, scales: ['x', null] },
      },
      scales: spec.scales,
      axes: spec.axes,
      series: spec.series,
      legend: { live: true },
      plugins: [navigation(spec.group), ...(spec.plugins || [])],
    };
    const chart = new uPlot(opts, spec.data, box);
    if (spec.caption) box.appendChild(el('p', { class: 'caption' }, spec.caption));
    spec.group.charts.push(chart);
    chartsById[spec.id] = chart;
    status.plots.push({
      id: spec.id,
      kind: spec.kind,
      station: spec.station === undefined ? null : spec.station,
      traces: chart.series.length - 1,
      points: chart.data[0].length,
      width: chart.width,
      height: chart.height,
    });
    return chart;
  }

  function modelStyle(index) {
    return { stroke: PALETTE[index % PALETTE.length], dash: DASHES[index % DASHES.length] };
  }

  function buildTimeCharts() {
    const container = document.getElementById('time-plots');
    const group = { charts: timeCharts, linked: () => document.getElementById('link-time').checked };
    const t = data.time.t_s;
    const axisLabel = data.time.axis.charAt(0).toUpperCase() + data.time.axis.slice(1);
    const timeAxis = { label: axisLabel, values: (u, vals) => vals.map((v) => +v.toFixed(6)) };

    addChart(container, {
      id: 'plot-wind',
      kind: 'wind',
      title: 'Vertical wind w_g (positive down): ' + data.time.wind,
      group,
      syncKey: 'gustload-time',
      data: [t, data.time.wg_ftps],
      height: 260,
      scales: { x: { time: false } },
      axes: [timeAxis, { label: 'w_g [ft/s]' }],
      series: [
        { label: 't [s]', value: fixed(4, ' s') },
        { label: 'w_g [ft/s]', stroke: WIND_COLOUR, width: 1.5, value: fixed(3) },
      ],
    });

    data.stations.forEach((station, j) => {
      const loadSeries = data.series.filter((s) => s.station === j);
      const flight = data.flight ? data.flight.channels.filter((c) => c.station === j) : [];
      const series = [{ label: 't [s]', value: fixed(4, ' s') }];
      for (const s of loadSeries) {
        const model = data.models[s.model];
        series.push(Object.assign({ label: model.legend, width: 1.5, value: fixed(4) },
                                  modelStyle(s.model)));
      }
      for (const c of flight) {
        series.push({ label: 'Flight data (' + c.column + ')', stroke: FLIGHT_COLOUR, width: 1.2,
                      value: fixed(4) });
      }
      addChart(container, {
        id: 'plot-load-' + j,
        kind: 'load',
        station: j,
        title: 'Normal load at ' + station.legend,
        group,
        syncKey: 'gustload-time',
        // Flight channels come on the study's grid (null where the record has no sample).
        data: [t, ...loadSeries.map((s) => s.dn_g), ...flight.map((c) => c.dn_g)],
        scales: { x: { time: false } },
        axes: [timeAxis, { label: 'Normal load \u0394n [g]', size: 60 }],
        series,
        caption: station.caption,
      });
    });
  }

  function buildFrequencyCharts() {
    const container = document.getElementById('frequency-plots');
    const group = { charts: frequencyCharts, linked: () => true };
    const f = data.frequency;
    data.stations.forEach((station, j) => {
      const responses = f.responses.filter((r) => r.station === j);
      const series = [{ label: '\u03c9 [rad/s]', value: precise(4) }];
      const columns = [];
      for (const r of responses) {
        const style = modelStyle(r.model);
        series.push({ label: data.models[r.model].legend, stroke: style.stroke, width: 1.5,
                      value: precise(4) });
        columns.push(r.continuous);
      }
      for (const r of responses) {
        series.push({ label: data.models[r.model].legend + ', triangle hold', show: false,
                      stroke: modelStyle(r.model).stroke, dash: [6, 4], width: 1.2,
                      value: precise(4) });
        columns.push(r.discrete);
      }
      addChart(container, {
        id: 'plot-frequency-' + j,
        kind: 'frequency',
        station: j,
        title: '|H(j\u03c9)| at ' + station.legend,
        group,
        syncKey: 'gustload-frequency',
        data: [f.omega_rad_per_s, ...columns],
        height: 320,
        scales: { x: { time: false, distr: 3, log: 10 }, y: { distr: 3, log: 10 } },
        axes: [{ label: '\u03c9 [rad/s]', values: decadeLabels },
               { label: '|H| [g/(ft/s)]', size: 70, values: decadeLabels }],
        series,
        caption: 'Nyquist frequency \u03c0/h = ' + f.nyquist_rad_per_s.toPrecision(4) + ' rad/s.',
      });
    });
  }

  // Vertical dashed lines with labels at the aircraft's named stations (uPlot draw hook).
  function stationMarkers(named) {
    return {
      hooks: {
        draw: (u) => {
          const ctx = u.ctx;
          ctx.save();
          ctx.strokeStyle = '#888888';
          ctx.fillStyle = '#444444';
          ctx.setLineDash([4, 4]);
          ctx.lineWidth = 1;
          ctx.font = Math.round(11 * devicePixelRatio) + 'px sans-serif';
          for (const s of named) {
            const x = Math.round(u.valToPos(s.d_ft, 'x', true));
            if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
            ctx.beginPath();
            ctx.moveTo(x, u.bbox.top);
            ctx.lineTo(x, u.bbox.top + u.bbox.height);
            ctx.stroke();
            ctx.fillText(s.name, x + 3, u.bbox.top + 12 * devicePixelRatio);
          }
          ctx.restore();
        },
      },
    };
  }

  function buildCabinChart() {
    const section = document.getElementById('cabin');
    if (!data.cabin) {
      section.appendChild(el('p', { class: 'help' },
          'This aircraft has no station but the c.g.: give the cabin as --from D1 --to D2 (ft).'));
      return;
    }
    const c = data.cabin;
    const series = [{ label: 'd [ft]', value: fixed(3, ' ft') }];
    const columns = [];
    for (const e of c.envelopes) {
      const style = modelStyle(e.model);
      const legend = data.models[e.model].legend;
      series.push({ label: 'max, ' + legend, stroke: style.stroke, width: 1.8, value: fixed(4) });
      series.push({ label: 'min, ' + legend, stroke: style.stroke, dash: [8, 4], width: 1.8,
                    value: fixed(4) });
      series.push({ label: 'rms, ' + legend, stroke: style.stroke, dash: [2, 3], width: 1.2,
                    show: false, value: fixed(4) });
      columns.push(e.dn_max_g, e.dn_min_g, e.rms_g);
    }
    addChart(document.getElementById('cabin-plots'), {
      id: 'plot-cabin',
      kind: 'cabin',
      title: 'Load envelope along the cabin, d = ' + c.from_ft + ' to ' + c.to_ft + ' ft',
      group: { charts: cabinCharts, linked: () => true },
      syncKey: 'gustload-cabin',
      data: [c.stations_ft, ...columns],
      scales: { x: { time: false } },
      axes: [{ label: 'Station d [ft], positive forward of the c.g.' },
             { label: 'Normal load \u0394n [g]', size: 60 }],
      series,
      plugins: [stationMarkers(c.named)],
      caption: c.stations_ft.length + ' listed stations (a grid every ' + c.step_ft +
          ' ft and every corner of the envelopes).',
    });
  }

  // The spectra section (gustload report --spectra): per station the up-crossing rates per flight
  // hour against the level on a log count axis (Rice's curve dashed, down to a tenth of the
  // smallest rate counted: below it the curve only squeezes the axis), and the loads' Welch PSDs
  // log-log (the sampled model spectrum dashed). Zero rates are gaps: a log axis has no 0.
  function buildSpectraCharts() {
    if (!data.spectra) return;
    document.getElementById('spectra').hidden = false;
    const sp = data.spectra;
    const positive = (v) => v.map((x) => (x != null && x > 0 ? x : null));
    const container = document.getElementById('spectra-plots');
    const levelGroup = { charts: spectraCharts, linked: () => false };
    const psdGroup = { charts: spectraCharts, linked: () => false };
    data.stations.forEach((station, j) => {
      const rows = sp.exceedance.filter((r) => r.station === j);
      const series = [{ label: 'y [g]', value: fixed(4, ' g') }];
      const columns = [];
      for (const r of rows) {
        const style = modelStyle(r.model);
        series.push({ label: data.models[r.model].legend + ', up', stroke: style.stroke,
                      width: 1.8, value: precise(4) });
        columns.push(positive(r.up_per_hour));
        series.push({ label: data.models[r.model].legend + ', down', stroke: style.stroke,
                      dash: [2, 3], width: 1.2, show: false, value: precise(4) });
        columns.push(positive(r.down_per_hour));
        if (r.rice_up_per_hour) {
          const counted = r.up_per_hour.filter((x) => x > 0);
          const lowest = counted.length ? Math.min(...counted) : 0;
          series.push({ label: 'Rice, ' + data.models[r.model].legend, stroke: style.stroke,
                        dash: [8, 4], width: 1.2, value: precise(4) });
          columns.push(r.rice_up_per_hour.map((x) => (x >= 0.1 * lowest && x > 0 ? x : null)));
        }
      }
      addChart(container, {
        id: 'plot-exceedance-' + j,
        kind: 'exceedance',
        station: j,
        title: 'Exceedances per flight hour at ' + station.legend,
        group: levelGroup,
        syncKey: 'gustload-exceedance-' + j,
        data: [sp.levels_g, ...columns],
        height: 320,
        scales: { x: { time: false }, y: { distr: 3, log: 10 } },
        axes: [{ label: 'Load level y [g]' },
               { label: 'Crossings per hour [1/h]', size: 70, values: decadeLabels }],
        series,
        caption: 'Up-crossings of +y (solid) and down-crossings of −y (dotted, hidden at ' +
            'first) over ' + (sp.duration_s / 3600).toPrecision(4) + ' h' +
            (sp.turbulence ? '; Rice\'s curve dashed, ' + sp.turbulence + '.' : '.'),
      });
      const psd = sp.psd.series.filter((s) => s.station === j);
      const psdSeries = [{ label: 'f [Hz]', value: precise(4) }];
      const psdColumns = [];
      for (const s of psd) {
        const style = modelStyle(s.model);
        psdSeries.push({ label: data.models[s.model].legend + ' (Welch)', stroke: style.stroke,
                         width: 1.6, value: precise(4) });
        psdColumns.push(positive(s.psd));
        if (s.sampled) {
          psdSeries.push({ label: data.models[s.model].legend + ', model', stroke: style.stroke,
                           dash: [8, 4], width: 1.2, value: precise(4) });
          psdColumns.push(positive(s.sampled));
        }
      }
      addChart(container, {
        id: 'plot-psd-' + j,
        kind: 'psd',
        station: j,
        title: 'PSD of the load at ' + station.legend,
        group: psdGroup,
        syncKey: 'gustload-psd',
        data: [sp.psd.frequency_hz, ...psdColumns],
        height: 320,
        scales: { x: { time: false, distr: 3, log: 10 }, y: { distr: 3, log: 10 } },
        axes: [{ label: 'f [Hz]', values: decadeLabels },
               { label: 'PSD [g²/Hz]', size: 70, values: decadeLabels }],
        series: psdSeries,
        caption: 'One-sided Welch estimate, ' + sp.psd.window + ' window, ' + sp.psd.segments +
            ' segments of ' + sp.psd.segment + ' samples (ν = ' +
            sp.psd.degrees_of_freedom.toFixed(1) + ' degrees of freedom a bin); ' +
            sp.psd.frequency_hz.length + ' of its ' + sp.psd.frequencies + ' frequencies shown' +
            (psd.some((s) => s.sampled) ? '; dashed: |H(e^{j2πfh})|² times the sampled ' +
                'turbulence spectrum.' : '.'),
      });
    });
  }

  function buildTable(container, table) {
    if (table.title) container.appendChild(el('h3', {}, table.title));
    const t = el('table', { class: 'data' });
    const head = el('tr');
    table.columns.forEach((c) => head.appendChild(el('th', { scope: 'col' }, c)));
    t.appendChild(el('thead')).appendChild(head);
    const body = t.appendChild(el('tbody'));
    table.rows.forEach((row, r) => {
      const tr = el('tr', (table.highlight || []).includes(r) ? { class: 'best' } : {});
      row.forEach((cell, c) => {
        const numeric = table.numeric && table.numeric[c];
        const best = (table.best_cells || []).some((b) => b[0] === r && b[1] === c);
        const cls = [numeric ? 'num' : '', best ? 'best' : ''].filter(Boolean).join(' ');
        tr.appendChild(el('td', cls ? { class: cls } : {}, cell == null ? '\u2013' : String(cell)));
      });
      body.appendChild(tr);
    });
    container.appendChild(t);
    if (table.note) container.appendChild(el('p', { class: 'note' }, table.note));
    status.tables += 1;
  }

  function buildTables() {
    const targets = {
      parameters: document.getElementById('parameter-tables'),
      validation: document.getElementById('validation-tables'),
      cabin: document.getElementById('cabin-tables'),
      scan: document.getElementById('scan-tables'),
      spectra: document.getElementById('spectra-tables'),
    };
    for (const table of data.tables) buildTable(targets[table.section] || targets.parameters, table);
    if (!data.tables.some((t) => t.section === 'validation')) {
      targets.validation.appendChild(el('p', { class: 'help' },
          'No flight data in this report: give --flight FILE --channel STATION=COLUMN (as for ' +
          '`gustload validate`) to overlay the records and compute the error table (Table 4).'));
    }
  }

  // The scan's hazard map (gustload report --scan FILE): its SVG as an image, shown only then.
  function buildScanSection() {
    if (!data.scan) return;
    const section = document.getElementById('scan');
    section.hidden = false;
    const img = el('img', {
      class: 'scan-map',
      alt: 'hazard map of ' + data.scan.source,
      src: 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(data.scan.svg),
    });
    document.getElementById('scan-figure').appendChild(img);
  }

  function buildHeader() {
    document.title = data.title;
    document.getElementById('title').textContent = data.title;
    document.getElementById('subtitle').textContent = data.subtitle;
    document.getElementById('command').textContent = data.command;
    document.getElementById('footer').textContent = data.generator +
        '. Buck & Newman, "Aircraft Acceleration Prediction Due to Atmospheric Disturbances with ' +
        'Flight Data Validation", J. Aircraft 2006. Loads in g, positive down (the paper\'s sign).';
    const nav = document.getElementById('contents');
    for (const [id, label] of [['time-series', 'Time series'], ['cabin', 'Cabin envelope'],
                               ...(data.scan ? [['scan', 'Hazard map']] : []),
                               ...(data.spectra ? [['spectra', 'Load spectra']] : []),
                               ['validation', 'Validation'],
                               ['parameters', 'Parameters, poles and zeros'],
                               ['frequency-response', 'Frequency response']]) {
      nav.appendChild(el('a', { href: '#' + id }, label));
    }
  }

  function resizeAll() {
    for (const chart of [...timeCharts, ...frequencyCharts, ...cabinCharts,
                          ...spectraCharts]) {
      const box = chart.root.parentNode;
      chart.setSize({ width: chartWidth(box.parentNode), height: chart.height });
    }
  }

  // With flight data, start zoomed on the validation windows (as Figs. 15-17 are); a
  // double-click shows the whole record.
  function zoomToWindows() {
    if (!data.flight || data.flight.windows_s.length === 0 || timeCharts.length === 0) return;
    const lo = Math.min(...data.flight.windows_s.map((w) => w[0]));
    const hi = Math.max(...data.flight.windows_s.map((w) => w[1]));
    timeCharts[0].setScale('x', { min: lo, max: hi });
  }

  buildHeader();
  buildTimeCharts();
  zoomToWindows();
  buildCabinChart();
  buildScanSection();
  buildSpectraCharts();
  buildTables();
  buildFrequencyCharts();
  let resizeTimer = null;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(resizeAll, 100);
  });
  status.ready = true;
})();
