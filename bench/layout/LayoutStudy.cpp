// layout_study: measures whether the pair list sliced by rows (SELL-C-sigma, LayoutKernels.h)
// would make the contact-force pass faster than the engine's CSR half list, on the real state
// of vboxsim's push-like scene (docs/performance.md, "The pair list sliced by rows (study)").
//
// It builds the scene through the C ABI as tools/vboxsim does, settles it, and captures the
// kernels' inputs of one settling step (no bonds) and of one bonded push step by installing a
// forwarding forces kernel (vbox_set_step_kernels). On each captured state it runs the
// engine's own kernel (libvboxrt, g++), (a) the study's CSR pass and (b) the sliced pass for
// several sigma, each compiled by g++ and clang-19, checks that every output is bit for bit
// the engine's, and times them interleaved.
#include "LayoutKernels.h"
#include "PushLikeScene.h"
#include "vboxrt.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace {

struct Options {
  int columns = 250, rows = 40;
  uint64_t settleSteps = 4000, pushSteps = 100; // the push state is captured at this step
  int reps = 300;
  std::vector<uint32_t> lanes = {8, 16};
  std::vector<uint32_t> sigmas = {1, 64, 1024};
  std::string only; // time only the engine and the variants whose name contains this
  // Before each timed run: "cold" sweeps a buffer of twice the L2 size through the cache, so
  // every pass starts with its data in L3 as in the engine's step (whose working set of about
  // 3.6 MB for 10,000 particles is larger than the 2 MB L2); "warm" runs the pass once first.
  bool warm = false;
};

[[noreturn]] void usage(const char *argv0) {
  std::fprintf(stderr,
               "usage: %s [--columns N] [--rows N] [--settle STEPS] [--push STEPS] "
               "[--reps N] [--lanes 8,16,32] [--sigmas S1,S2,...] [--only NAME] "
               "[--cache cold|warm]\n",
               argv0);
  std::exit(2);
}

Options parse(int argc, char **argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (i + 1 >= argc)
      usage(argv[0]);
    char *end = nullptr;
    const char *value = argv[++i];
    long long n = std::strtoll(value, &end, 10);
    bool number = *end == '\0' && n > 0;
    if (a == "--columns" && number) o.columns = static_cast<int>(n);
    else if (a == "--rows" && number) o.rows = static_cast<int>(n);
    else if (a == "--settle" && number) o.settleSteps = static_cast<uint64_t>(n);
    else if (a == "--push" && number) o.pushSteps = static_cast<uint64_t>(n);
    else if (a == "--reps" && number) o.reps = static_cast<int>(n);
    else if (a == "--only") o.only = value;
    else if (a == "--cache" && (std::string(value) == "cold" || std::string(value) == "warm"))
      o.warm = std::string(value) == "warm";
    else if (a == "--sigmas" || a == "--lanes") {
      std::vector<uint32_t> &list = a == "--sigmas" ? o.sigmas : o.lanes;
      list.clear();
      for (const char *p = value; *p;) {
        long long s = std::strtoll(p, &end, 10);
        if (end == p || s <= 0 || (*end != ',' && *end != '\0'))
          usage(argv[0]);
        list.push_back(static_cast<uint32_t>(s));
        p = *end ? end + 1 : end;
      }
    } else usage(argv[0]);
  }
  bool lanesOk = !o.lanes.empty();
  for (uint32_t l : o.lanes)
    lanesOk = lanesOk && (l == 8 || l == 16 || l == 32);
  if (o.columns < 2 || o.sigmas.empty() || !lanesOk)
    usage(argv[0]);
  return o;
}

void check(vbox_world *w, int status) {
  if (status != VBOX_OK) {
    std::fprintf(stderr, "layout_study: %s\n", vbox_last_error(w));
    std::exit(status);
  }
}

// The force kernel's inputs at the start of one step, copied out of the world, and the chunks
// the engine ran it on.
struct Captured {
  vbox_kernel_config cfg{};
  vbox_kernel_view view{};
  uint64_t n = 0, pairs = 0;
  std::vector<double> x, y, vx, vy, spin, radius;
  std::vector<uint32_t> pairOffset, pairI, pairJ, inOffset, inPair;
  std::vector<double> pairFs;
  std::vector<int32_t> pairBond;
  std::vector<vbox_bond> bonds;
  std::vector<vbox_bond_params> bondParams;
  std::vector<std::pair<uint64_t, uint64_t>> chunks;
};

Captured *capturing = nullptr;

template <typename T> std::vector<T> copyOf(const T *p, uint64_t count) {
  return p ? std::vector<T>(p, p + count) : std::vector<T>();
}

extern "C" void forwardingForces(const vbox_kernel_config *cfg, vbox_kernel_view *v,
                                 uint64_t begin, uint64_t end) {
  if (capturing && capturing->chunks.empty()) {
    Captured &c = *capturing;
    c.cfg = *cfg;
    c.view = *v;
    c.n = v->n;
    c.pairs = v->pairOffset[v->n];
    c.x = copyOf(v->x, c.n);
    c.y = copyOf(v->y, c.n);
    c.vx = copyOf(v->vx, c.n);
    c.vy = copyOf(v->vy, c.n);
    c.spin = copyOf(v->spin, c.n);
    c.radius = copyOf(v->radius, c.n);
    c.pairOffset = copyOf(v->pairOffset, c.n + 1);
    c.inOffset = copyOf(v->inOffset, c.n + 1);
    c.pairI = copyOf(v->pairI, c.pairs);
    c.pairJ = copyOf(v->pairJ, c.pairs);
    c.inPair = copyOf(v->inPair, c.pairs);
    c.pairFs = copyOf(v->pairFs, c.pairs);
    c.pairBond = copyOf(v->pairBond, c.pairs);
    c.bonds = copyOf(v->bonds, v->nBonds);
    uint64_t nParams = 0;
    if (v->bondParamsByBond)
      nParams = v->nBonds;
    else
      for (const vbox_bond &b : c.bonds)
        nParams = std::max<uint64_t>(nParams, b.params + 1u);
    c.bondParams = copyOf(v->bondParams, nParams);
  }
  if (capturing)
    capturing->chunks.push_back({begin, end});
  vbox_kernel_contact_forces(cfg, v, begin, end);
}

// One step of w with its forces kernel forwarded through the capture.
Captured captureStep(vbox_world *w) {
  Captured c;
  capturing = &c;
  vbox_set_step_kernels(w, ~0u, forwardingForces, vbox_kernel_integrate);
  check(w, vbox_cycle(w, 1));
  vbox_set_step_kernels(w, 0u, nullptr, nullptr);
  capturing = nullptr;
  return c;
}

// What a force pass writes, in the CSR order (pair entries k, bonds by index, particles).
struct Outputs {
  std::vector<double> fx, fy, moment, pairFs;
  std::vector<vbox_pair_force> pairB;
  std::vector<vbox_bond> bonds;
  std::vector<layout_sums> sums; // per chunk
};

// The CSR state a pass runs on: the captured inputs, restored before every run.
struct CsrState {
  const Captured *in;
  vbox_kernel_config cfg;
  vbox_kernel_view view;
  Outputs out;
  std::vector<double> chunkLedger;
  std::vector<int64_t> chunkStatus;

  explicit CsrState(const Captured &c) : in(&c), cfg(c.cfg), view(c.view) {
    cfg.features &= ~static_cast<uint32_t>(VBOX_FEAT_WALLS); // the pairs' pass only
    out.fx.assign(c.n, 0.0);
    out.fy.assign(c.n, 0.0);
    out.moment.assign(c.n, 0.0);
    out.pairB.assign(c.pairs + 1, vbox_pair_force{0.0, 0.0, 0.0});
    out.sums.assign(c.chunks.size(), layout_sums{});
    uint64_t slots = c.chunks.back().first / c.cfg.chunkSize + 1;
    chunkLedger.assign(slots * VBOX_LEDGER_SLOTS, 0.0);
    chunkStatus.assign(2 * slots, 0);
    view.x = const_cast<double *>(c.x.data());
    view.y = const_cast<double *>(c.y.data());
    view.vx = const_cast<double *>(c.vx.data());
    view.vy = const_cast<double *>(c.vy.data());
    view.spin = const_cast<double *>(c.spin.data());
    view.radius = c.radius.data();
    view.fx = out.fx.data();
    view.fy = out.fy.data();
    view.moment = out.moment.data();
    view.pairOffset = c.pairOffset.data();
    view.pairI = c.pairI.data();
    view.pairJ = c.pairJ.data();
    view.pairBond = c.pairBond.data();
    view.pairB = out.pairB.data();
    view.inOffset = c.inOffset.data();
    view.inPair = c.inPair.data();
    view.bondParams = c.bondParams.data();
    view.chunkLedger = chunkLedger.data();
    view.chunkStatus = chunkStatus.data();
    restore();
  }
  void restore() {
    out.pairFs = in->pairFs;
    out.bonds = in->bonds;
    view.pairFs = out.pairFs.data();
    view.bonds = out.bonds.data();
    std::fill(chunkLedger.begin(), chunkLedger.end(), 0.0);
    std::fill(chunkStatus.begin(), chunkStatus.end(), 0);
  }
  // The engine's kernel's ledger slots as layout_sums, per chunk.
  void engineSums() {
    for (size_t c = 0; c < in->chunks.size(); ++c) {
      const double *l = chunkLedger.data() + in->chunks[c].first / cfg.chunkSize * VBOX_LEDGER_SLOTS;
      const int64_t *st = chunkStatus.data() + 2 * (in->chunks[c].first / cfg.chunkSize);
      out.sums[c] = {l[VBOX_LEDGER_CONTACT_STRAIN], l[VBOX_LEDGER_BOND_STRAIN],
                     l[VBOX_LEDGER_SLIP],           l[VBOX_LEDGER_BOND_BREAK],
                     l[VBOX_LEDGER_BONDS_BROKEN],   st[0] == VBOX_GUARD_OVERLAP ? st[1] : -1};
    }
  }
};

constexpr uint32_t kNoSlot = UINT32_MAX;

// The sliced layout of a captured state: rows grouped per chunk into windows of sigma rows,
// sorted by length (longest first, stable) inside each window, cut into slices of C rows.
struct SlicedState {
  const Captured *in;
  const uint32_t C; // rows per slice
  uint32_t sigma;
  bool slotParamsOn; // the bonds' parameters copied per slot (layout_sliced_view::slotParams)
  bool contiguous;   // the particle arrays copied in slice order (LAYOUT_CONTIGUOUS_ROWS)
  bool bondTable;    // the bonds left in table order (LAYOUT_BOND_TABLE)
  bool records;      // body B's side as records per slot (LAYOUT_RECORDS)
  vbox_kernel_config cfg;
  layout_sliced_view view{};
  std::vector<uint32_t> sliceStart, sliceRows, sliceRealRows, rowLen, slotJ, bondParamIndex;
  std::vector<uint32_t> chunkSlice; // chunk c is slices [chunkSlice[c], chunkSlice[c + 1])
  std::vector<uint32_t> slotOf;     // CSR pair k -> slot
  std::vector<double> slotFs0, bondFn0, bondFs0, bondM0;
  std::vector<uint64_t> bondIntact0;
  std::vector<double> slotFs, slotBx, slotBy, slotBm, bondFn, bondFs, bondM, fx, fy, moment;
  std::vector<uint64_t> bondIntact;
  std::vector<double> slotParams;
  std::vector<layout_sums> sums;
  std::vector<uint32_t> posOf; // particle -> its position in the arrays the pass reads
  std::vector<double> px, py, pvx, pvy, pspin, pradius; // the particles in slice order

  std::vector<int32_t> slotBond;
  std::vector<vbox_bond> bonds; // the table, for bondTable

  std::vector<vbox_pair_force> slotRecords;

  SlicedState(const Captured &c, uint32_t lanes, uint32_t sigmaRows, bool perSlotParams,
              bool sliceOrder, bool inTable, bool asRecords)
      : in(&c), C(lanes), sigma(sigmaRows), slotParamsOn(perSlotParams), contiguous(sliceOrder),
        bondTable(inTable), records(asRecords), cfg(c.cfg) {
    slotOf.assign(c.pairs, kNoSlot);
    sliceStart.push_back(0);
    for (auto [begin, end] : c.chunks) {
      chunkSlice.push_back(static_cast<uint32_t>(sliceRows.size() / C));
      std::vector<uint32_t> order(end - begin);
      std::iota(order.begin(), order.end(), static_cast<uint32_t>(begin));
      auto length = [&](uint32_t i) { return c.pairOffset[i + 1] - c.pairOffset[i]; };
      for (size_t w = 0; w < order.size(); w += sigma)
        std::stable_sort(order.begin() + w, order.begin() + std::min(order.size(), w + sigma),
                         [&](uint32_t a, uint32_t b) { return length(a) > length(b); });
      for (size_t s0 = 0; s0 < order.size(); s0 += C) {
        uint32_t real = static_cast<uint32_t>(std::min<size_t>(C, order.size() - s0));
        uint32_t width = 0;
        for (uint32_t l = 0; l < C; ++l) {
          uint32_t row = order[s0 + (l < real ? l : 0)];
          sliceRows.push_back(row);
          rowLen.push_back(l < real ? length(row) : 0);
          width = std::max(width, rowLen.back());
        }
        sliceRealRows.push_back(real);
        uint32_t q0 = sliceStart.back();
        for (uint32_t col = 0; col < width; ++col)
          for (uint32_t l = 0; l < C; ++l) {
            uint32_t row = sliceRows[sliceRows.size() - C + l];
            bool valid = col < rowLen[rowLen.size() - C + l];
            uint32_t k = c.pairOffset[row] + col;
            uint32_t q = q0 + col * C + l;
            slotJ.push_back(valid ? c.pairJ[k] : row);
            slotFs0.push_back(valid ? c.pairFs[k] : 0.0);
            int32_t b = valid ? c.pairBond[k] : -1;
            slotBond.push_back(b);
            bool intact = b >= 0 && !c.bonds[b].broken;
            if (intact && c.bondParams[c.view.bondParamsByBond ? b : c.bonds[b].params].kind !=
                              VBOX_BOND_ELASTIC) {
              std::fprintf(stderr, "layout_study: only elastic bonds are sliced\n");
              std::exit(1);
            }
            bondIntact0.push_back(intact);
            bondParamIndex.push_back(
                intact ? (c.view.bondParamsByBond ? static_cast<uint32_t>(b) : c.bonds[b].params)
                       : 0u);
            bondFn0.push_back(intact ? c.bonds[b].fn : 0.0);
            bondFs0.push_back(intact ? c.bonds[b].fs : 0.0);
            bondM0.push_back(intact ? c.bonds[b].m : 0.0);
            if (valid)
              slotOf[k] = q;
          }
        sliceStart.push_back(q0 + width * C);
      }
    }
    chunkSlice.push_back(static_cast<uint32_t>(sliceRows.size() / C));
    const size_t slots = sliceStart.back();
    posOf.resize(c.n);
    std::iota(posOf.begin(), posOf.end(), 0u);
    const size_t positions = contiguous ? sliceRows.size() : c.n;
    if (contiguous) {
      // Position s C + l holds slice s's row l (a padded lane: a copy of the slice's first
      // row, never read as a row); every slot's partner is renamed to its position.
      for (size_t p = 0; p < sliceRows.size(); ++p)
        if (p % C < sliceRealRows[p / C])
          posOf[sliceRows[p]] = static_cast<uint32_t>(p);
      auto inSliceOrder = [&](const std::vector<double> &a) {
        std::vector<double> r(positions);
        for (size_t p = 0; p < positions; ++p)
          r[p] = a[sliceRows[p]];
        return r;
      };
      px = inSliceOrder(c.x);
      py = inSliceOrder(c.y);
      pvx = inSliceOrder(c.vx);
      pvy = inSliceOrder(c.vy);
      pspin = inSliceOrder(c.spin);
      pradius = inSliceOrder(c.radius);
      for (size_t sl = 0; sl < sliceRealRows.size(); ++sl)
        for (uint32_t q = sliceStart[sl]; q < sliceStart[sl + 1]; ++q) {
          uint32_t l = (q - sliceStart[sl]) % C, col = (q - sliceStart[sl]) / C;
          slotJ[q] = col < rowLen[sl * C + l] ? posOf[slotJ[q]] : static_cast<uint32_t>(sl * C + l);
        }
    }
    slotBx.assign(slots, 0.0);
    slotBy.assign(slots, 0.0);
    slotBm.assign(slots, 0.0);
    fx.assign(positions, 0.0);
    fy.assign(positions, 0.0);
    moment.assign(positions, 0.0);
    sums.assign(c.chunks.size(), layout_sums{});
    view.x = contiguous ? px.data() : c.x.data();
    view.y = contiguous ? py.data() : c.y.data();
    view.vx = contiguous ? pvx.data() : c.vx.data();
    view.vy = contiguous ? pvy.data() : c.vy.data();
    view.spin = contiguous ? pspin.data() : c.spin.data();
    view.radius = contiguous ? pradius.data() : c.radius.data();
    view.fx = fx.data();
    view.fy = fy.data();
    view.moment = moment.data();
    view.sliceStart = sliceStart.data();
    view.sliceRows = sliceRows.data();
    view.sliceRealRows = sliceRealRows.data();
    view.rowLen = rowLen.data();
    view.slotJ = slotJ.data();
    view.slotBx = slotBx.data();
    view.slotBy = slotBy.data();
    view.slotBm = slotBm.data();
    view.bondParamIndex = bondParamIndex.data();
    view.bondParams = c.bondParams.data();
    view.lanes = C;
    if (records) {
      slotRecords.assign(slots, vbox_pair_force{0.0, 0.0, 0.0});
      view.slotRecords = slotRecords.data();
    }
    view.slotBond = slotBond.data();
    view.bondParamsByBond = c.view.bondParamsByBond;
    if (slotParamsOn) {
      slotParams.assign(9 * slots, 0.0);
      for (size_t q = 0; q < slots; ++q) {
        const vbox_bond_params &p = c.bondParams.empty() ? vbox_bond_params{} : c.bondParams[bondParamIndex[q]];
        const double fields[9] = {p.fnLimit, p.fsLimit, p.bendArm, p.knA, p.ksA,
                                  p.knI,     p.cn,      p.cs,      p.cb};
        for (size_t f = 0; f < 9; ++f)
          slotParams[f * slots + q] = fields[f];
      }
      view.slotParams = slotParams.data();
    }
    view.slots = slots;
    restore();
  }
  std::string name() const {
    return "C" + std::to_string(C) + "_sigma" + std::to_string(sigma) + (slotParamsOn ? "_slotparams" : "") +
           (contiguous ? "_sliceorder" : "") + (bondTable ? "_bondtable" : "") +
           (records ? "_records" : "");
  }
  int mode(int bonded) const {
    return (bonded ? LAYOUT_BONDED : 0) | (slotParamsOn ? LAYOUT_SLOT_PARAMS : 0) |
           (contiguous ? LAYOUT_CONTIGUOUS_ROWS : 0) | (bondTable ? LAYOUT_BOND_TABLE : 0) |
           (records ? LAYOUT_RECORDS : 0);
  }
  // Body B's side of slot q.
  double bx(uint32_t q) const { return records ? slotRecords[q].fx : slotBx[q]; }
  double by(uint32_t q) const { return records ? slotRecords[q].fy : slotBy[q]; }
  double bm(uint32_t q) const { return records ? slotRecords[q].mb : slotBm[q];
  }
  size_t slots() const { return sliceStart.back(); }
  void restore() {
    slotFs = slotFs0;
    bondFn = bondFn0;
    bondFs = bondFs0;
    bondM = bondM0;
    bondIntact = bondIntact0;
    if (bondTable) {
      bonds = in->bonds;
      view.bonds = bonds.data();
    }
    view.slotFs = slotFs.data();
    view.bondFn = bondFn.data();
    view.bondFs = bondFs.data();
    view.bondM = bondM.data();
    view.bondIntact = bondIntact.data();
  }
};

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Counts the outputs of the sliced pass that differ from the CSR pass's in any bit: own sides,
// totals with the incoming records (in the gather's order), shear histories, body B's
// records and bonds.
uint64_t slicedMismatches(const SlicedState &s, const CsrState &ref) {
  const Captured &c = *s.in;
  const Outputs &r = ref.out;
  uint64_t bad = 0;
  for (uint64_t i = 0; i < c.n; ++i) {
    const uint32_t p = s.posOf[i];
    bad += !sameBits(s.fx[p], r.fx[i]) + !sameBits(s.fy[p], r.fy[i]) +
           !sameBits(s.moment[p], r.moment[i]);
    double tx = r.fx[i], ty = r.fy[i], tm = r.moment[i];
    double ux = s.fx[p], uy = s.fy[p], um = s.moment[p];
    for (uint32_t e = c.inOffset[i]; e < c.inOffset[i + 1]; ++e) {
      uint32_t k = c.inPair[e], q = s.slotOf[k];
      tx += r.pairB[k].fx;
      ty += r.pairB[k].fy;
      tm += r.pairB[k].mb;
      ux += s.bx(q);
      uy += s.by(q);
      um += s.bm(q);
    }
    bad += !sameBits(tx, ux) + !sameBits(ty, uy) + !sameBits(tm, um);
  }
  for (uint64_t k = 0; k < c.pairs; ++k) {
    uint32_t q = s.slotOf[k];
    bad += !sameBits(s.slotFs[q], r.pairFs[k]) + !sameBits(s.bx(q), r.pairB[k].fx) +
           !sameBits(s.by(q), r.pairB[k].fy) + !sameBits(s.bm(q), r.pairB[k].mb);
    int32_t b = c.pairBond[k];
    if (b >= 0 && !c.bonds[b].broken) {
      const vbox_bond &rb = r.bonds[b];
      if (s.bondTable)
        bad += !sameBits(s.bonds[b].fn, rb.fn) + !sameBits(s.bonds[b].fs, rb.fs) +
               !sameBits(s.bonds[b].m, rb.m) + (s.bonds[b].broken != rb.broken);
      else
        bad += !sameBits(s.bondFn[q], rb.fn) + !sameBits(s.bondFs[q], rb.fs) +
               !sameBits(s.bondM[q], rb.m) + (s.bondIntact[q] != (rb.broken ? 0u : 1u));
    }
  }
  return bad;
}

uint64_t csrMismatches(const CsrState &a, const CsrState &b) {
  const Outputs &x = a.out, &y = b.out;
  uint64_t bad = 0;
  for (size_t i = 0; i < x.fx.size(); ++i)
    bad += !sameBits(x.fx[i], y.fx[i]) + !sameBits(x.fy[i], y.fy[i]) +
           !sameBits(x.moment[i], y.moment[i]);
  for (size_t k = 0; k < x.pairFs.size(); ++k)
    bad += !sameBits(x.pairFs[k], y.pairFs[k]) + !sameBits(x.pairB[k].fx, y.pairB[k].fx) +
           !sameBits(x.pairB[k].fy, y.pairB[k].fy) + !sameBits(x.pairB[k].mb, y.pairB[k].mb);
  for (size_t k = 0; k < x.bonds.size(); ++k)
    bad += !sameBits(x.bonds[k].fn, y.bonds[k].fn) + !sameBits(x.bonds[k].fs, y.bonds[k].fs) +
           !sameBits(x.bonds[k].m, y.bonds[k].m) + (x.bonds[k].broken != y.bonds[k].broken);
  for (size_t c = 0; c < x.sums.size(); ++c) {
    const layout_sums &p = x.sums[c], &q = y.sums[c];
    bad += !sameBits(p.contactStrain, q.contactStrain) + !sameBits(p.bondStrain, q.bondStrain) +
           !sameBits(p.slip, q.slip) + !sameBits(p.bondBreak, q.bondBreak) +
           !sameBits(p.bondsBroken, q.bondsBroken) + (p.flagged != q.flagged);
  }
  return bad;
}

// The largest relative difference of the sliced pass's ledger sums from the CSR pass's (the
// lanes add in another order), and whether the counts and flags agree.
double ledgerDifference(const SlicedState &s, const CsrState &ref, bool *countsAgree) {
  double worst = 0.0;
  *countsAgree = true;
  auto rel = [](double a, double b) {
    double scale = std::max(std::abs(a), std::abs(b));
    return scale > 0.0 ? std::abs(a - b) / scale : 0.0;
  };
  for (size_t c = 0; c < s.sums.size(); ++c) {
    const layout_sums &p = s.sums[c], &q = ref.out.sums[c];
    worst = std::max({worst, rel(p.contactStrain, q.contactStrain), rel(p.bondStrain, q.bondStrain),
                      rel(p.slip, q.slip), rel(p.bondBreak, q.bondBreak)});
    *countsAgree = *countsAgree && p.bondsBroken == q.bondsBroken && p.flagged == q.flagged;
  }
  return worst;
}

struct Variant {
  std::string name;
  std::function<void()> restore, run;
  std::vector<double> seconds;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Runs, checks and times every variant on one captured state; returns the mismatch count.
uint64_t study(const char *phase, const Captured &c, const Options &o) {
  const int bonded = (c.cfg.features & VBOX_FEAT_ELASTIC_BONDS) != 0;
  // The study's passes are the engine's for this case only.
  const uint32_t features = c.cfg.features | (c.view.worldFeatures & VBOX_FEAT_UNIFORM_MATERIAL);
  const uint32_t needed = VBOX_FEAT_HERTZ | VBOX_FEAT_UNIFORM_MATERIAL | VBOX_FEAT_LEDGER;
  if ((features & needed) != needed || (features & (VBOX_FEAT_LINEAR | VBOX_FEAT_CONTACT_BONDS))) {
    std::fprintf(stderr, "layout_study: the %s state is not uniform Hertz with the ledger on "
                 "(features 0x%x)\n", phase, features);
    std::exit(1);
  }
  uint64_t intact = 0;
  for (const vbox_bond &b : c.bonds)
    intact += !b.broken;
  std::printf("{\"phase\": \"%s\", \"particles\": %llu, \"pairs\": %llu, \"intact_bonds\": %llu, "
              "\"chunks\": %zu}\n",
              phase, static_cast<unsigned long long>(c.n),
              static_cast<unsigned long long>(c.pairs), static_cast<unsigned long long>(intact),
              c.chunks.size());

  CsrState engine(c), csrGcc(c), csrClang(c);
  // One state per variant (each view points at its own arrays).
  std::vector<std::unique_ptr<SlicedState>> sliced, slicedClang;
  // Per C and sigma the rows where they are; for the last sigma also the particles in slice
  // order and (bonded) the bonds' parameters per slot and the bonds left in table order.
  for (uint32_t lanes : o.lanes)
    for (uint32_t sigma : o.sigmas)
      for (int kind = 0; kind < (sigma == o.sigmas.back() ? 5 : 1); ++kind) {
        if (!bonded && (kind == 2 || kind == 3))
          continue;
        for (auto *set : {&sliced, &slicedClang})
          set->push_back(std::make_unique<SlicedState>(c, lanes, sigma, kind == 2, kind == 1,
                                                       kind == 3, kind == 4));
      }

  std::vector<Variant> variants;
  auto csrVariant = [&](const char *name, CsrState &st, auto kernel) {
    variants.push_back({name, [&st] { st.restore(); }, [&st, &c, kernel, bonded] {
                          for (size_t k = 0; k < c.chunks.size(); ++k)
                            kernel(&st.cfg, &st.view, c.chunks[k].first, c.chunks[k].second,
                                   bonded, &st.out.sums[k]);
                        }, {}});
  };
  variants.push_back({"engine_gcc", [&] { engine.restore(); },
                      [&] {
                        for (auto [b, e] : c.chunks)
                          vbox_kernel_contact_forces(&engine.cfg, &engine.view, b, e);
                      },
                      {}});
  csrVariant("csr_gcc", csrGcc, layout_csr_forces_gcc);
  csrVariant("csr_clang", csrClang, layout_csr_forces_clang);
  auto slicedVariant = [&](std::string name, SlicedState &st, auto kernel) {
    variants.push_back({name, [&st] { st.restore(); }, [&st, &c, kernel, bonded] {
                          for (size_t k = 0; k < c.chunks.size(); ++k)
                            kernel(&st.cfg, &st.view, st.chunkSlice[k], st.chunkSlice[k + 1],
                                   st.mode(bonded), &st.sums[k]);
                        }, {}});
  };
  for (size_t s = 0; s < sliced.size(); ++s) {
    slicedVariant("sliced_gcc_" + sliced[s]->name(), *sliced[s], layout_sliced_forces_gcc);
    slicedVariant("sliced_clang_" + slicedClang[s]->name(), *slicedClang[s],
                  layout_sliced_forces_clang);
  }

  // What slicing one list costs here (the study's construction, std::stable_sort per window:
  // an upper bound for a list build's counting sort by row length and slot fill).
  {
    auto t0 = std::chrono::steady_clock::now();
    SlicedState timed(c, o.lanes.back(), o.sigmas.back(), false, false, false, false);
    auto t1 = std::chrono::steady_clock::now();
    std::printf("{\"phase\": \"%s\", \"slice_build_us\": %.1f, \"C\": %u, \"sigma\": %u}\n",
                phase, 1e6 * std::chrono::duration<double>(t1 - t0).count(), timed.C,
                timed.sigma);
  }

  // Integrate's gather of the incoming records: from the CSR records, and from the slots of
  // the sliced states with the last C and sigma, as three arrays and as records (the same sums
  // in the same order).
  std::vector<double> own(3 * c.n), totalRecords(3 * c.n), totalSlots(3 * c.n),
      totalSlotRecords(3 * c.n);
  const SlicedState *plain = nullptr, *withRecords = nullptr;
  for (const auto &st : sliced)
    if (st->C == o.lanes.back() && st->sigma == o.sigmas.back() && !st->slotParamsOn &&
        !st->contiguous && !st->bondTable)
      (st->records ? withRecords : plain) = st.get();
  std::vector<uint32_t> inSlot(c.pairs);
  for (uint64_t e = 0; e < c.pairs; ++e)
    inSlot[e] = plain->slotOf[c.inPair[e]];
  auto recordsVariant = [&](const char *name, auto gather, const uint32_t *in,
                            const vbox_pair_force *records, std::vector<double> &total) {
    variants.push_back({name, [] {}, [&, gather, in, records] {
                          gather(c.n, c.inOffset.data(), in, records, own.data(), total.data());
                        }, {}});
  };
  auto slotsVariant = [&](const char *name, auto gather) {
    variants.push_back({name, [] {}, [&, gather] {
                          gather(c.n, c.inOffset.data(), inSlot.data(), plain->slotBx.data(),
                                 plain->slotBy.data(), plain->slotBm.data(), own.data(),
                                 totalSlots.data());
                        }, {}});
  };
  recordsVariant("gather_records_gcc", layout_gather_records_gcc, c.inPair.data(),
                 csrGcc.out.pairB.data(), totalRecords);
  recordsVariant("gather_records_clang", layout_gather_records_clang, c.inPair.data(),
                 csrGcc.out.pairB.data(), totalRecords);
  slotsVariant("gather_slots_gcc", layout_gather_slots_gcc);
  slotsVariant("gather_slots_clang", layout_gather_slots_clang);
  recordsVariant("gather_slot_records_gcc", layout_gather_records_gcc, inSlot.data(),
                 withRecords->slotRecords.data(), totalSlotRecords);
  recordsVariant("gather_slot_records_clang", layout_gather_records_clang, inSlot.data(),
                 withRecords->slotRecords.data(), totalSlotRecords);

  // The checks, on one run of each from the captured inputs.
  for (Variant &v : variants) {
    v.restore();
    v.run();
  }
  engine.engineSums();
  for (uint64_t i = 0; i < c.n; ++i) { // the gathers ran before the passes: again
    own[3 * i] = csrGcc.out.fx[i];
    own[3 * i + 1] = csrGcc.out.fy[i];
    own[3 * i + 2] = csrGcc.out.moment[i];
  }
  for (Variant &v : variants)
    if (v.name.rfind("gather_", 0) == 0)
      v.run();
  uint64_t bad = 0;
  auto report = [&](const std::string &what, uint64_t mismatches) {
    bad += mismatches;
    std::printf("{\"phase\": \"%s\", \"check\": \"%s\", \"mismatched_values\": %llu}\n", phase,
                what.c_str(), static_cast<unsigned long long>(mismatches));
  };
  report("csr_gcc == engine_gcc", csrMismatches(csrGcc, engine));
  report("csr_clang == engine_gcc", csrMismatches(csrClang, engine));
  uint64_t gatherBad = 0;
  for (size_t e = 0; e < totalRecords.size(); ++e)
    gatherBad += !sameBits(totalRecords[e], totalSlots[e]) +
                 !sameBits(totalRecords[e], totalSlotRecords[e]);
  report("gather_slots == gather_slot_records == gather_records", gatherBad);
  for (auto *set : {&sliced, &slicedClang})
    for (const auto &owned : *set) {
      const SlicedState &s = *owned;
      const char *cc = set == &sliced ? "gcc" : "clang";
      report("sliced_" + std::string(cc) + "_" + s.name() + " == engine_gcc",
             slicedMismatches(s, engine));
      bool countsAgree = false;
      double rel = ledgerDifference(s, engine, &countsAgree);
      std::printf("{\"phase\": \"%s\", \"sliced\": \"%s_%s\", \"ledger_max_rel_diff\": %.3e, "
                  "\"ledger_counts_agree\": %s}\n",
                  phase, cc, s.name().c_str(), rel, countsAgree ? "true" : "false");
      if (!countsAgree)
        ++bad;
    }
  for (const auto &s : sliced)
    if (!s->slotParamsOn && !s->contiguous && !s->bondTable && !s->records)
      std::printf("{\"phase\": \"%s\", \"C\": %u, \"sigma\": %u, \"slots\": %zu, "
                "\"padding\": %.4f, \"slices\": %zu}\n",
                phase, s->C, s->sigma, s->slots(), 1.0 - static_cast<double>(c.pairs) / s->slots(),
                s->sliceRealRows.size());

  // The timings: every repetition runs each variant once from the restored inputs, in an
  // order rotated by one each repetition.
  if (!o.only.empty())
    variants.erase(std::remove_if(variants.begin() + 1, variants.end(),
                                  [&](const Variant &v) {
                                    return v.name.find(o.only) == std::string::npos;
                                  }),
                   variants.end());
  std::vector<double> sweep(2 * 2 * 1024 * 1024 / sizeof(double), 1.0); // 2 x the 2 MB L2
  double sink = 0.0;
  for (int r = 0; r < o.reps; ++r)
    for (size_t m = 0; m < variants.size(); ++m) {
      Variant &v = variants[(m + r) % variants.size()];
      if (o.warm) {
        v.restore();
        v.run();
      } else {
        for (double &x : sweep) {
          sink += x;
          x = sink * 0.0 + 1.0;
        }
      }
      v.restore();
      auto t0 = std::chrono::steady_clock::now();
      v.run();
      auto t1 = std::chrono::steady_clock::now();
      v.seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
    }
  if (sink < 0.0)
    std::printf("%g\n", sink); // keeps the sweep
  const double base = median(variants[0].seconds);
  for (const Variant &v : variants) {
    double med = median(v.seconds), best = *std::min_element(v.seconds.begin(), v.seconds.end());
    std::printf("{\"phase\": \"%s\", \"variant\": \"%s\", \"median_us\": %.1f, \"min_us\": %.1f, "
                "\"ns_per_pair\": %.3f, \"ns_per_particle\": %.3f, \"vs_engine\": %.3f}\n",
                phase, v.name.c_str(), 1e6 * med, 1e6 * best, 1e9 * med / c.pairs,
                1e9 * med / c.n, med / base);
  }
  return bad;
}

} // namespace

int main(int argc, char **argv) {
  Options o = parse(argc, argv);
  vbox_world *w = vbox_create();
  if (!w)
    return 4;
  // tools/vboxsim's scene (docs/performance.md "The scene"), on one thread.
  check(w, vbox_set_param(w, VBOX_PARAM_THREADS, 1));
  vbox::PushLikeBox box;
  check(w, vbox::buildPushLikeScene(w, o.columns, o.rows, &box));
  check(w, vbox_cycle(w, o.settleSteps - 1));
  const Captured settling = captureStep(w);

  check(w, vbox::startPushLikePush(w));
  check(w, vbox_cycle(w, o.pushSteps - 1));
  const Captured push = captureStep(w);

  // The captured views keep the world's pointers for what the passes do not read (the
  // material arrays of a uniform material, the walls): the world lives until the end.
  uint64_t bad = study("settling", settling, o) + study("push", push, o);
  vbox_destroy(w);
  std::printf("{\"mismatched_values_total\": %llu}\n", static_cast<unsigned long long>(bad));
  return bad == 0 ? 0 : 1;
}
