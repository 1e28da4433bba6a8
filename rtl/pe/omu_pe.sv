// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_pe: one OMU processing element. It owns one first-level subtree of the octree (tree
// depths 1..16: one child of the root) in 8 banks of 64-bit node words and applies OctoMap's
// updateNode() to it exactly (see docs/pe.md and ../shared/spec/octomap-semantics.md).
//
// Memory layout
//   bank i, row r: node word (omu_pkg::node_t) of child i of the node whose ptr is r.
//   row 0, bank 0: the PE root (the depth-1 node); banks 1..7 of row 0 are unused.
//   Rows 1..Rows-1 are allocated on demand: from the prune stack first, then never-used rows
//   in increasing order. A pruned node's row goes back on the stack.
//   A leaf word is {ptr 0, tags 0, lo}. An inner word is {ptr, tags, lo = max of children}.
//
// Request port (valid/ready; req_i must hold while req_valid_i & !req_ready_o):
//   OpUpdate  key + hit: one updateNode(key, hit ? cfg_hit_i : cfg_miss_i). No response.
//   OpQuery   key: search(key); one response (status, depth, log-odds).
//   OpRead    row = {key.y, key.x}, bank = key.z[2:0]: one response with that node word
//             (0 for a row outside the memory).
//   OpClear   empties the map and the allocator, clears the sticky overflow. No response.
// Requests are executed one at a time in arrival order, so a query or read sees every
// request accepted before it.
// Response port (valid/ready; rsp_o holds while rsp_valid_o & !rsp_ready_i).
//
// Configuration inputs are sampled when a request is accepted.
//
// clr_i (soft reset) is a synchronous clear: at the next edge the PE is in its reset state
// (empty map and allocator, counters 0, overflow_o low); a request or response handshaking in
// that cycle is dropped. The banks keep their contents (not needed: the map is empty).
//
// Memory full: an update that needs more new rows than are free is refused before it
// changes anything; overflow_o (sticky until err_clear_i or OpClear) and cnt_refused_o
// record it. Updates that need no new row keep working.
//
// Timing of one update (cycles from acceptance to ready again): one cycle per level walked
// down (a row read per level, all 8 banks at once), one per row allocated, one per level
// written back on the way up; the walk up stops at the first ancestor whose word does not
// change. A no-op update (leaf already at the clamp) costs the walk down only.
`include "omu_assert.svh"

module omu_pe #(
  parameter int unsigned Rows = 4096,  // rows per bank (paper: 4096)
  parameter int unsigned CntW = 48,    // counter width
  localparam int unsigned RowW = $clog2(Rows),
  localparam int unsigned RowCntW = $clog2(Rows + 1)
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,
  input  logic                  clr_i,        // synchronous clear (soft reset)

  // Configuration (fixed point, see omu_pkg)
  input  omu_pkg::logodds_t     cfg_hit_i,
  input  omu_pkg::logodds_t     cfg_miss_i,
  input  omu_pkg::logodds_t     cfg_clamp_min_i,
  input  omu_pkg::logodds_t     cfg_clamp_max_i,
  input  omu_pkg::logodds_t     cfg_occ_thres_i,

  // Requests
  input  logic                  req_valid_i,
  output logic                  req_ready_o,
  input  omu_pkg::pe_req_t      req_i,

  // Responses (OpQuery, OpRead)
  output logic                  rsp_valid_o,
  input  logic                  rsp_ready_i,
  output omu_pkg::pe_rsp_t      rsp_o,

  // Status
  output logic                  idle_o,
  output logic                  overflow_o,   // sticky: an update was refused (memory full)
  input  logic                  err_clear_i,  // clears overflow_o
  output logic                  root_valid_o, // the PE root (depth-1 node) exists
  output omu_pkg::word_t        root_word_o,  // copy of row 0, bank 0

  // Counters (cleared by rst_ni and clr_i, not by OpClear)
  output logic [CntW-1:0]       cnt_updates_o,
  output logic [CntW-1:0]       cnt_noops_o,
  output logic [CntW-1:0]       cnt_prunes_o,
  output logic [CntW-1:0]       cnt_expands_o,
  output logic [CntW-1:0]       cnt_refused_o,
  output logic [CntW-1:0]       cnt_busy_o,
  output logic [RowCntW-1:0]    rows_used_o,  // rows holding nodes, row 0 included
  output logic [RowCntW-1:0]    rows_hwm_o,   // high-water mark of rows_used_o

  // Events: a prune, an expansion, a created path node, a refused update (at most one per
  // cycle), for the simulation event log (omu_pe_tracer); unused by the design.
  output omu_pkg::pe_event_t    event_o
);

  localparam int unsigned NB = omu_pkg::NumBanks;
  localparam int unsigned LW = omu_pkg::LogOddsW;
  localparam int unsigned Levels = omu_pkg::TreeDepth;  // path entries, index = depth - 1
  // Depths of the PE's subtree: the PE root (depth 1) down to the leaves (TreeDepth = 16).
  localparam logic [omu_pkg::DepthW-1:0] DepthRoot = omu_pkg::DepthW'(1);
  localparam logic [omu_pkg::DepthW-1:0] DepthLeaf = omu_pkg::DepthW'(omu_pkg::TreeDepth);
  localparam logic [omu_pkg::DepthW-1:0] DepthLast = DepthLeaf - omu_pkg::DepthW'(1);

  typedef logic [NB*LW-1:0] rowvals_t;  // the 8 log-odds of one row, bank i at [16i +: 16]

  typedef enum logic [2:0] {
    StIdle,      // waiting for a request
    StDown,      // rdata holds row R_d of the path; decide, then read the next row
    StAlloc,     // take one new row per level below the terminal node
    StUp,        // write back one level per cycle, leaf first
    StReadWait,  // rdata holds the word of an OpRead
    StRsp        // response waiting for rsp_ready_i
  } state_e;

  // ---------------------------------------------------------------------------------------
  // Helpers
  // ---------------------------------------------------------------------------------------
  // Index of the child of the depth-`depth` node on the path to `k` (computeChildIdx).
  // k is an omu_pkg::key_t passed as a vector ({z, y, x}; Yosys 0.23 cannot select struct
  // members of a function argument).
  function automatic logic [2:0] key_child(logic [3*omu_pkg::KeyW-1:0] k, logic [4:0] depth);
    logic [3:0] b;
    b = 4'(DepthLast - depth);
    // Bit b of each axis as the LSB of a shift (a cycle-based simulator does one shift per
    // axis, without the bounds checks of a variable bit select).
    key_child = {1'(k[47:32] >> b), 1'(k[31:16] >> b), 1'(k[15:0] >> b)};
  endfunction

  function automatic logic [1:0] leaf_tag(logic [LW-1:0] lo, logic [LW-1:0] thres);
    leaf_tag = ($signed(lo) >= $signed(thres)) ? omu_pkg::TagOccupied : omu_pkg::TagFree;
  endfunction

  function automatic logic [LW-1:0] row_val(rowvals_t v, logic [2:0] i);
    row_val = v[i*LW +: LW];
  endfunction

  // ---------------------------------------------------------------------------------------
  // State
  // ---------------------------------------------------------------------------------------
  state_e state_d, state_q;
  logic [1:0]         op_d, op_q;
  omu_pkg::key_t      key_d, key_q;
  logic [LW-1:0]      delta_d, delta_q, cmin_d, cmin_q, cmax_d, cmax_q, thres_d, thres_q;
  logic [omu_pkg::DepthW-1:0] depth_d, depth_q;   // level being walked (1..16)
  logic [4:0]         dterm_d, dterm_q;   // depth of the terminal node of the walk down
  logic               expand_d, expand_q; // terminal node was pruned: rows below are expanded
  logic [LW-1:0]      tlo_d, tlo_q;       // log-odds of the pruned terminal node
  omu_pkg::word_t     par_d, par_q;       // W_{d-1} during the walk down
  logic [31:0]        cw_d, cw_q;         // {tags, lo} of the level below's new word (walk up)

  // Path: entry l (= depth - 1) describes the node W_{l+1} and the row R_{l+1} holding it.
  logic [RowW-1:0]    prow_q [Levels];    // R_{l+1}
  omu_pkg::word_t     pword_q [Levels];   // W_{l+1} as read (or as initialised by StAlloc)
  rowvals_t           pvals_q [Levels];   // the 8 log-odds of R_{l+1}
  logic [Levels-1:0]  pfresh_q;           // R_{l+1} was allocated by this update

  logic               path_we_row, path_we_word, path_we_vals, path_we_fresh;
  logic [3:0]         path_row_idx, path_word_idx, path_vals_idx, path_fresh_idx;
  logic [RowW-1:0]    path_row_val;
  omu_pkg::word_t     path_word_val;
  rowvals_t           path_vals_val;
  logic               path_fresh_val;
  logic               path_we_word2;      // second word write port (StAlloc: next level)
  logic [3:0]         path_word2_idx;
  omu_pkg::word_t     path_word2_val;

  logic [RowCntW-1:0] next_unused_d, next_unused_q;
  logic               root_valid_d, root_valid_q;
  omu_pkg::word_t     root_word_d, root_word_q;
  logic               overflow_d, overflow_q;
  omu_pkg::pe_rsp_t   rsp_d, rsp_q;

  logic [CntW-1:0]    cnt_updates_q, cnt_noops_q, cnt_prunes_q, cnt_expands_q, cnt_refused_q;
  logic [CntW-1:0]    cnt_busy_q;
  logic               inc_update, inc_noop, inc_prune, inc_expand, inc_refused;

  // Banks
  logic [NB-1:0]      bank_req, bank_we;
  logic [RowW-1:0]    bank_addr;
  omu_pkg::word_t     bank_wdata [NB];
  omu_pkg::word_t     bank_rdata [NB];

  // Prune stack
  logic               stk_push, stk_pop, stk_clear, stk_empty, stk_full;
  logic [RowW-1:0]    stk_push_data, stk_top;
  logic [RowCntW-1:0] stk_count;

  // ---------------------------------------------------------------------------------------
  // Datapath views
  // ---------------------------------------------------------------------------------------
  logic [3:0]         lvl;            // depth_q - 1
  logic [2:0]         bank_cur;       // bank of W_d in R_d (0 for the PE root)
  logic [2:0]         bank_child;     // bank of W_{d+1} in R_{d+1}
  omu_pkg::node_t     w_cur;          // W_d from the read data (StDown)
  rowvals_t           rd_vals;        // values of the row just read
  logic               w_exists;
  logic [4:0]         need_rows;
  logic [RowCntW:0]   avail_rows;
  logic               noop;
  logic [RowW-1:0]    alloc_row;      // row taken in StAlloc

  assign lvl        = 4'(depth_q - 5'd1);
  assign bank_cur   = (depth_q == DepthRoot) ? 3'd0 : key_child(key_q, 5'(depth_q - 5'd1));

  // Operand isolation, as for the walk up below: the views of the row just read are used in
  // StDown only (the control's StDown branch, the refuse event, the assertions on StDown);
  // elsewhere they are 0.
  always_comb begin
    rd_vals    = '0;
    w_cur      = '0;
    w_exists   = 1'b0;
    need_rows  = '0;
    avail_rows = '0;
    noop       = 1'b0;
    if (state_q == StDown) begin
      for (int unsigned i = 0; i < NB; i++) begin
        rd_vals[i*LW +: LW] = bank_rdata[i][LW-1:0];
      end
      w_cur = bank_rdata[bank_cur];
      w_exists = (depth_q == DepthRoot) ? root_valid_q
                 : (par_q[16 + 2*bank_cur +: 2] != omu_pkg::TagUnknown);
      need_rows  = DepthLeaf - depth_q;
      avail_rows = (RowCntW+1)'(stk_count) + (RowCntW+1)'(Rows) - (RowCntW+1)'(next_unused_q);
      noop = w_exists &&
          ((!delta_q[LW-1] && ($signed(w_cur.lo) >= $signed(cmax_q))) ||
           ((delta_q[LW-1] || delta_q == '0) && ($signed(w_cur.lo) <= $signed(cmin_q))));
    end
  end

  // Walk up, level j = depth_q: the new word of W_j.
  omu_pkg::node_t     up_old;         // W_j before this update (pword)
  rowvals_t           up_vals;        // row R_{j+1} with the new child value
  logic [15:0]        up_tags;        // W_j's tags with the new child tag
  logic [1:0]         up_ctag;
  logic [15:0]        up_child_tags;
  logic [LW-1:0]      up_child_lo;
  logic               up_all_leaf, up_all_eq, up_prune;
  logic [LW-1:0]      up_max;
  logic               up_max_valid;
  omu_pkg::node_t     up_new;
  logic [LW-1:0]      up_sum_lo;
  logic signed [LW:0] up_sum;
  logic               up_early;       // unchanged ancestor: stop without writing
  omu_pkg::word_t     fill_word;      // siblings of a fresh row

  // Operand isolation: the walk-up datapath is only used in StUp (its outputs feed the StUp
  // branch of the control and the prune event, which happens only in StUp). Outside StUp the
  // whole block is skipped and its outputs are 0, so a cycle-based simulator does not evaluate
  // it while the PE is idle or walks down, and in silicon it does not toggle.
  always_comb begin
    bank_child = '0;
    up_old = '0;
    up_child_tags = '0;
    up_child_lo = '0;
    up_ctag = '0;
    up_sum = '0;
    up_sum_lo = '0;
    up_tags = '0;
    up_vals = '0;
    up_all_leaf = 1'b0;
    up_all_eq = 1'b0;
    up_max = '0;
    up_max_valid = 1'b0;
    up_prune = 1'b0;
    up_new = '0;
    up_early = 1'b0;
    fill_word = '0;
    if (state_q == StUp) begin
      bank_child = key_child(key_q, depth_q);
      up_old = pword_q[lvl];
      up_child_tags = cw_q[31:16];
      up_child_lo   = cw_q[LW-1:0];
      up_ctag = (up_child_tags != '0) ? omu_pkg::TagInner : leaf_tag(up_child_lo, thres_q);
      up_sum = $signed({up_old.lo[LW-1], up_old.lo}) + $signed({delta_q[LW-1], delta_q});
      if (up_sum < $signed({cmin_q[LW-1], cmin_q})) begin
        up_sum_lo = cmin_q;
      end else if (up_sum > $signed({cmax_q[LW-1], cmax_q})) begin
        up_sum_lo = cmax_q;
      end else begin
        up_sum_lo = up_sum[LW-1:0];
      end

      up_tags = up_old.tags;
      up_tags[2*bank_child +: 2] = up_ctag;
      up_vals = pvals_q[depth_q[3:0]];  // row R_{j+1} is path entry j
      up_vals[bank_child*LW +: LW] = up_child_lo;
      up_all_leaf = 1'b1;
      up_all_eq = 1'b1;
      for (int unsigned i = 0; i < NB; i++) begin
        if (up_tags[2*i +: 2] == omu_pkg::TagUnknown || up_tags[2*i +: 2] == omu_pkg::TagInner) begin
          up_all_leaf = 1'b0;
        end
        if (row_val(up_vals, 3'(i)) != row_val(up_vals, 3'd0)) begin
          up_all_eq = 1'b0;
        end
        if (up_tags[2*i +: 2] != omu_pkg::TagUnknown &&
            (!up_max_valid || $signed(row_val(up_vals, 3'(i))) > $signed(up_max))) begin
          up_max = row_val(up_vals, 3'(i));
          up_max_valid = 1'b1;
        end
      end
      up_prune = up_all_leaf && up_all_eq;

      if (depth_q == DepthLeaf) begin
        up_new.lo = up_sum_lo;
      end else if (up_prune) begin
        up_new.lo = row_val(up_vals, 3'd0);
      end else begin
        up_new.ptr  = up_old.ptr;
        up_new.tags = up_tags;
        up_new.lo   = up_max;
      end
      up_early = (depth_q < dterm_q) && (up_new == up_old);

      if (expand_q) begin
        fill_word[LW-1:0] = tlo_q;
      end
    end
  end

  // ---------------------------------------------------------------------------------------
  // Control
  // ---------------------------------------------------------------------------------------
  always_comb begin
    state_d       = state_q;
    op_d          = op_q;
    key_d         = key_q;
    delta_d       = delta_q;
    cmin_d        = cmin_q;
    cmax_d        = cmax_q;
    thres_d       = thres_q;
    depth_d       = depth_q;
    dterm_d       = dterm_q;
    expand_d      = expand_q;
    tlo_d         = tlo_q;
    par_d         = par_q;
    cw_d          = cw_q;
    next_unused_d = next_unused_q;
    root_valid_d  = root_valid_q;
    root_word_d   = root_word_q;
    overflow_d    = overflow_q;
    rsp_d         = rsp_q;

    req_ready_o   = 1'b0;
    bank_req      = '0;
    bank_we       = '0;
    bank_addr     = '0;
    for (int unsigned i = 0; i < NB; i++) bank_wdata[i] = '0;

    stk_push      = 1'b0;
    stk_pop       = 1'b0;
    stk_clear     = 1'b0;
    stk_push_data = '0;

    path_we_row   = 1'b0;  path_row_idx   = '0;  path_row_val   = '0;
    path_we_word  = 1'b0;  path_word_idx  = '0;  path_word_val  = '0;
    path_we_word2 = 1'b0;  path_word2_idx = '0;  path_word2_val = '0;
    path_we_vals  = 1'b0;  path_vals_idx  = '0;  path_vals_val  = '0;
    path_we_fresh = 1'b0;  path_fresh_idx = '0;  path_fresh_val = 1'b0;

    inc_update = 1'b0;  inc_noop = 1'b0;  inc_prune = 1'b0;  inc_expand = 1'b0;
    inc_refused = 1'b0;
    alloc_row = '0;

    if (err_clear_i) overflow_d = 1'b0;

    unique case (state_q)
      StIdle: begin
        req_ready_o = 1'b1;
        if (req_valid_i) begin
          op_d    = req_i.op;
          key_d   = req_i.key;
          delta_d = req_i.hit ? cfg_hit_i : cfg_miss_i;
          cmin_d  = cfg_clamp_min_i;
          cmax_d  = cfg_clamp_max_i;
          thres_d = cfg_occ_thres_i;
          unique case (req_i.op)
            omu_pkg::OpUpdate, omu_pkg::OpQuery: begin
              inc_update = (req_i.op == omu_pkg::OpUpdate);
              // Read the PE root (row 0, bank 0).
              bank_req[0] = 1'b1;
              depth_d = DepthRoot;
              path_we_row = 1'b1;  path_row_idx = 4'd0;  path_row_val = '0;
              path_we_fresh = 1'b1;  path_fresh_idx = 4'd0;  path_fresh_val = 1'b0;
              par_d = '0;
              state_d = StDown;
            end
            omu_pkg::OpRead: begin
              if ({req_i.key.y, req_i.key.x} < 32'(Rows)) begin
                bank_req[req_i.key.z[2:0]] = 1'b1;
                bank_addr = RowW'({req_i.key.y, req_i.key.x});
              end
              state_d = StReadWait;
            end
            default: begin  // OpClear
              stk_clear     = 1'b1;
              next_unused_d = RowCntW'(1);
              root_valid_d  = 1'b0;
              root_word_d   = '0;
              overflow_d    = 1'b0;
            end
          endcase
        end
      end

      StDown: begin
        // Record W_d and the row's values.
        path_we_word = 1'b1;  path_word_idx = lvl;
        path_word_val = w_exists ? w_cur : '0;
        path_we_vals = 1'b1;  path_vals_idx = lvl;  path_vals_val = rd_vals;
        if (w_exists && depth_q != DepthLeaf && w_cur.tags != '0) begin
          // Inner node: read its children row.
          bank_req  = '1;
          bank_addr = w_cur.ptr[RowW-1:0];
          par_d     = w_cur;
          depth_d   = depth_q + 5'd1;
          path_we_row = 1'b1;  path_row_idx = 4'(depth_q);  path_row_val = w_cur.ptr[RowW-1:0];
          path_we_fresh = 1'b1;  path_fresh_idx = 4'(depth_q);  path_fresh_val = 1'b0;
        end else if (op_q == omu_pkg::OpQuery) begin
          // Terminal: leaf at depth 16, pruned node, or missing node.
          rsp_d = '0;
          rsp_d.op = omu_pkg::OpQuery;
          rsp_d.depth = depth_q;
          if (w_exists) begin
            rsp_d.status = leaf_tag(w_cur.lo, thres_q);
            rsp_d.lo = w_cur.lo;
          end else begin
            rsp_d.status = omu_pkg::TagUnknown;
          end
          state_d = StRsp;
        end else if (noop) begin
          inc_noop = 1'b1;
          state_d = StIdle;
        end else if ((RowCntW+1)'(need_rows) > avail_rows) begin
          inc_refused = 1'b1;
          overflow_d = 1'b1;
          state_d = StIdle;
        end else begin
          dterm_d  = depth_q;
          expand_d = w_exists;   // a terminal node that exists below depth 16 is pruned
          tlo_d    = w_exists ? w_cur.lo : '0;
          if (depth_q == DepthLeaf) begin
            state_d = StUp;
          end else begin
            state_d = StAlloc;
          end
        end
      end

      StAlloc: begin
        // Level depth_q (dterm..15): new row for the children of W_d, R_{d+1}.
        if (!stk_empty) begin
          alloc_row = stk_top;
          stk_pop = 1'b1;
        end else begin
          alloc_row = next_unused_q[RowW-1:0];
          next_unused_d = next_unused_q + RowCntW'(1);
        end
        inc_expand = expand_q;
        path_we_row = 1'b1;  path_row_idx = 4'(depth_q);  path_row_val = alloc_row;
        path_we_fresh = 1'b1;  path_fresh_idx = 4'(depth_q);  path_fresh_val = 1'b1;
        path_we_vals = 1'b1;  path_vals_idx = 4'(depth_q);
        path_vals_val = expand_q ? {NB{tlo_q}} : '0;
        // W_d gets its children row; an expanded node gets 8 leaf children of its value.
        path_we_word = 1'b1;  path_word_idx = lvl;
        path_word_val = '0;
        path_word_val[63:32] = 32'(alloc_row);
        if (expand_q) begin
          path_word_val[31:16] = {NB{leaf_tag(tlo_q, thres_q)}};
          path_word_val[LW-1:0] = tlo_q;
        end
        // W_{d+1} starts as a leaf: value 0 (created) or the pruned value (expanded).
        path_we_word2 = 1'b1;  path_word2_idx = 4'(depth_q);
        path_word2_val = '0;
        if (expand_q) path_word2_val[LW-1:0] = tlo_q;
        if (depth_q == DepthLast) begin
          depth_d = DepthLeaf;
          state_d = StUp;
        end else begin
          depth_d = depth_q + 5'd1;
        end
      end

      StUp: begin
        if (!up_early) begin
          bank_addr = prow_q[lvl];
          for (int unsigned i = 0; i < NB; i++) begin
            bank_wdata[i] = (3'(i) == bank_cur) ? up_new : fill_word;
            if (3'(i) == bank_cur || pfresh_q[lvl]) begin
              bank_req[i] = 1'b1;
              bank_we[i] = 1'b1;
            end
          end
          if (depth_q == DepthRoot) begin
            root_valid_d = 1'b1;
            root_word_d  = up_new;
          end
        end
        if (depth_q != DepthLeaf && up_prune) begin
          stk_push = 1'b1;
          stk_push_data = prow_q[depth_q[3:0]];
          inc_prune = 1'b1;
        end
        cw_d = up_new[31:0];
        if (up_early || depth_q == DepthRoot) begin
          state_d = StIdle;
        end else begin
          depth_d = depth_q - 5'd1;
        end
      end

      StReadWait: begin
        rsp_d = '0;
        rsp_d.op = omu_pkg::OpRead;
        if ({key_q.y, key_q.x} < 32'(Rows)) begin
          rsp_d.word = bank_rdata[key_q.z[2:0]];
        end
        state_d = StRsp;
      end

      StRsp: begin
        if (rsp_ready_i) state_d = StIdle;
      end

      default: state_d = StIdle;
    endcase
  end

  assign rsp_valid_o  = (state_q == StRsp);
  assign rsp_o        = rsp_q;
  assign idle_o       = (state_q == StIdle);
  assign overflow_o   = overflow_q;
  assign root_valid_o = root_valid_q;
  assign root_word_o  = root_word_q;
  assign rows_used_o  = next_unused_q - stk_count;
  assign rows_hwm_o   = next_unused_q;
  assign cnt_updates_o = cnt_updates_q;
  assign cnt_noops_o   = cnt_noops_q;
  assign cnt_prunes_o  = cnt_prunes_q;
  assign cnt_expands_o = cnt_expands_q;
  assign cnt_refused_o = cnt_refused_q;
  assign cnt_busy_o    = cnt_busy_q;

  // ---------------------------------------------------------------------------------------
  // Registers
  // ---------------------------------------------------------------------------------------
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q       <= StIdle;
      op_q          <= '0;
      key_q         <= '0;
      delta_q       <= '0;
      cmin_q        <= '0;
      cmax_q        <= '0;
      thres_q       <= '0;
      depth_q       <= DepthRoot;
      dterm_q       <= DepthRoot;
      expand_q      <= 1'b0;
      tlo_q         <= '0;
      par_q         <= '0;
      cw_q          <= '0;
      next_unused_q <= RowCntW'(1);
      root_valid_q  <= 1'b0;
      root_word_q   <= '0;
      overflow_q    <= 1'b0;
      rsp_q         <= '0;
      cnt_updates_q <= '0;
      cnt_noops_q   <= '0;
      cnt_prunes_q  <= '0;
      cnt_expands_q <= '0;
      cnt_refused_q <= '0;
      cnt_busy_q    <= '0;
    end else if (clr_i) begin
      state_q       <= StIdle;
      op_q          <= '0;
      key_q         <= '0;
      delta_q       <= '0;
      cmin_q        <= '0;
      cmax_q        <= '0;
      thres_q       <= '0;
      depth_q       <= DepthRoot;
      dterm_q       <= DepthRoot;
      expand_q      <= 1'b0;
      tlo_q         <= '0;
      par_q         <= '0;
      cw_q          <= '0;
      next_unused_q <= RowCntW'(1);
      root_valid_q  <= 1'b0;
      root_word_q   <= '0;
      overflow_q    <= 1'b0;
      rsp_q         <= '0;
      cnt_updates_q <= '0;
      cnt_noops_q   <= '0;
      cnt_prunes_q  <= '0;
      cnt_expands_q <= '0;
      cnt_refused_q <= '0;
      cnt_busy_q    <= '0;
    end else begin
      state_q       <= state_d;
      op_q          <= op_d;
      key_q         <= key_d;
      delta_q       <= delta_d;
      cmin_q        <= cmin_d;
      cmax_q        <= cmax_d;
      thres_q       <= thres_d;
      depth_q       <= depth_d;
      dterm_q       <= dterm_d;
      expand_q      <= expand_d;
      tlo_q         <= tlo_d;
      par_q         <= par_d;
      cw_q          <= cw_d;
      next_unused_q <= next_unused_d;
      root_valid_q  <= root_valid_d;
      root_word_q   <= root_word_d;
      overflow_q    <= overflow_d;
      rsp_q         <= rsp_d;
      if (inc_update)  cnt_updates_q <= cnt_updates_q + CntW'(1);
      if (inc_noop)    cnt_noops_q   <= cnt_noops_q + CntW'(1);
      if (inc_prune)   cnt_prunes_q  <= cnt_prunes_q + CntW'(1);
      if (inc_expand)  cnt_expands_q <= cnt_expands_q + CntW'(1);
      if (inc_refused) cnt_refused_q <= cnt_refused_q + CntW'(1);
      if (state_q != StIdle) cnt_busy_q <= cnt_busy_q + CntW'(1);
    end
  end

  // Path registers: no reset needed (every entry is written before it is read in a walk).
  always_ff @(posedge clk_i) begin
    if (path_we_row)   prow_q[path_row_idx]     <= path_row_val;
    if (path_we_word)  pword_q[path_word_idx]   <= path_word_val;
    if (path_we_word2) pword_q[path_word2_idx]  <= path_word2_val;
    if (path_we_vals)  pvals_q[path_vals_idx]   <= path_vals_val;
    if (path_we_fresh) pfresh_q[path_fresh_idx] <= path_fresh_val;
  end

  // ---------------------------------------------------------------------------------------
  // Banks and prune stack
  // ---------------------------------------------------------------------------------------
  for (genvar b = 0; b < NB; b++) begin : gen_bank
    omu_sram_1rw #(
      .Depth(Rows),
      .Width(omu_pkg::WordW)
    ) u_bank (
      .clk_i,
      .rst_ni,
      .req_i   (bank_req[b]),
      .we_i    (bank_we[b]),
      .addr_i  (bank_addr),
      .wdata_i (bank_wdata[b]),
      .rdata_o (bank_rdata[b])
    );
  end : gen_bank

  omu_prune_stack #(
    .Depth(Rows),
    .Width(RowW)
  ) u_stack (
    .clk_i,
    .rst_ni,
    .clear_i     (stk_clear || clr_i),
    .push_i      (stk_push),
    .push_data_i (stk_push_data),
    .pop_i       (stk_pop),
    .top_o       (stk_top),
    .empty_o     (stk_empty),
    .full_o      (stk_full),
    .count_o     (stk_count)
  );

  // ---------------------------------------------------------------------------------------
  // Events
  // ---------------------------------------------------------------------------------------
  always_comb begin
    event_o = '0;
    if (state_q == StAlloc) begin
      event_o.valid = 1'b1;
      event_o.kind  = expand_q ? omu_pkg::EvExpand : omu_pkg::EvCreate;
      event_o.depth = depth_q;
      event_o.row   = 32'(path_row_val);
      event_o.value = expand_q ? tlo_q : '0;
    end else if (inc_prune) begin
      event_o.valid = 1'b1;
      event_o.kind  = omu_pkg::EvPrune;
      event_o.depth = depth_q;
      event_o.row   = 32'(stk_push_data);
      event_o.value = up_new.lo;
    end else if (inc_refused) begin
      event_o.valid = 1'b1;
      event_o.kind  = omu_pkg::EvRefuse;
      event_o.depth = depth_q;
      event_o.row   = 32'(need_rows);
    end
  end

  // ---------------------------------------------------------------------------------------
  // Assertions
  // ---------------------------------------------------------------------------------------
  `OMU_ASSERT_INIT(RowsRange_A, Rows >= 2 && Rows <= (1 << 30))
  `OMU_ASSERT(ReqStable_A, req_valid_i && !req_ready_o && !clr_i |=>
                           req_valid_i && $stable(req_i))
  `OMU_ASSERT(RspStable_A, rsp_valid_o && !rsp_ready_i && !clr_i |=>
                           rsp_valid_o && $stable(rsp_o))
  `OMU_ASSERT(DescendPtrInRange_A,
              state_q == StDown && w_exists && depth_q != DepthLeaf && w_cur.tags != '0 |->
              w_cur.ptr != '0 && w_cur.ptr < 32'(Rows))
  `OMU_ASSERT(LeafHasNoChildren_A,
              state_q == StDown && w_exists && depth_q == DepthLeaf |-> w_cur.tags == '0)
  `OMU_ASSERT(NextUnusedInRange_A, next_unused_q >= RowCntW'(1) && next_unused_q <= RowCntW'(Rows))
  `OMU_ASSERT(AllocHasRow_A, state_q == StAlloc |-> !stk_empty || next_unused_q < RowCntW'(Rows))
  `OMU_ASSERT(NoStackOverflow_A, stk_push |-> !stk_full)
  `OMU_ASSERT(DepthInRange_A, depth_q >= DepthRoot && depth_q <= DepthLeaf)
  // The three event sources are exclusive (one state each), so no event is lost.
  `OMU_ASSERT(OneEventPerCycle_A, $onehot0({state_q == StAlloc, inc_prune, inc_refused}))

endmodule : omu_pe
