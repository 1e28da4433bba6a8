// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_pe: one OMU processing element. It owns one first-level subtree of the octree (tree
// depths 1..16: one child of the root) in 8 banks of 64-bit node words and applies OctoMap's
// updateNode() to it exactly (see docs/pe.md and ../shared/spec/octomap-semantics.md).
//
// Memory layout
//   bank i, row r: node word (omu_pkg::node_t) of child i of the node whose ptr is r.
//   The PE root (the depth-1 node) is a register (root_word_o); row 0 is not used for nodes.
//   Rows 1..Rows-1 are allocated on demand: from the prune stack first, then never-used rows
//   in increasing order. A pruned node's row goes back on the stack.
//   A leaf word is {ptr 0, tags 0, lo}. An inner word is {ptr, tags, lo = max of children}.
//
// Path cache
//   Slot s (1..15) holds one row of tree level s+1 (the children of a depth-s node): its row
//   number, its 8 words and a dirty bit per word. A row can only ever sit in the slot of its
//   level, so a row is in the cache at most once. A walk for key k takes level j+1 from slot j
//   when the slot is valid and holds the row W_j(k).ptr (a hit); only the first missing level
//   is read from the banks (one level per cycle, the read data bypassed into the walk). The
//   cache is write-back: a slot is written to the banks (its dirty words only) when another
//   row of its level replaces it, or before an OpRead; a row freed by a prune is dropped from
//   its slot unwritten. Everything a walk needs (the words of the path and their siblings) is
//   in the slots, so the walk up writes registers only. An update whose terminal node is
//   cached costs one cycle when it is a no-op (OctoMap's early abort).
//
// Request port (valid/ready; req_i must hold while req_valid_i & !req_ready_o):
//   OpUpdate  key + hit: one updateNode(key, hit ? cfg_hit_i : cfg_miss_i). No response.
//             With req_comb_i: the combined clamped add of ../shared/spec/exact-reordering.md
//             (B) instead, value := min(H, max(L, (value, or 0 if unknown) + D)) with D, L, H
//             from req_d_i, req_l_i, req_h_i: any run of updates of one voxel, composed. A
//             hit or a miss is the case (delta, clamp_min, clamp_max), and the datapath is the
//             same; only the early no-op differs: a combined update of an existing node is a
//             no-op when it leaves the value as it is, a hit or a miss when OctoMap's own test
//             says so (the value at the clamp in the update's direction).
//   OpQuery   key: search(key); one response (status, depth, log-odds).
//   OpRead    row = {key.y, key.x}, bank = key.z[2:0]: one response with that node word
//             (row 0 bank 0: the PE root word; 0 for a row outside the memory).
//   OpClear   empties the map, the cache and the allocator, clears the sticky overflow.
// Requests enter a 2-entry queue (req_ready_o = queue not full, a registered signal) with the
// configuration inputs sampled at that moment, and are executed one at a time in arrival
// order, so a query or read sees every request accepted before it.
// Response port (valid/ready; rsp_o holds while rsp_valid_o & !rsp_ready_i).
//
// clr_i (soft reset) is a synchronous clear: at the next edge the PE is in its reset state
// (empty map, cache and queue, counters 0, overflow_o low); a request or response
// handshaking in that cycle is dropped.
//
// Memory full: an update that needs more new rows than are free is refused before it
// changes anything; overflow_o (sticky until err_clear_i or OpClear) and cnt_refused_o
// record it. Updates that need no new row keep working.
//
// The order of allocations and prunes is that of the uncached PE (levels allocated top down,
// prunes pushed leaf first, one request after the other), so the rows and the words of the
// live nodes are exactly those of omu::PeModel; rows on the free stack may hold older data.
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
  input  logic                  req_comb_i,   // OpUpdate: the combined clamped add (D, L, H)
  input  logic signed [omu_pkg::LogOddsW:0] req_d_i,  // D (17 bits: |D| <= H - L)
  input  omu_pkg::logodds_t     req_l_i,      // L
  input  omu_pkg::logodds_t     req_h_i,      // H (L <= H)

  // Responses (OpQuery, OpRead)
  output logic                  rsp_valid_o,
  input  logic                  rsp_ready_i,
  output omu_pkg::pe_rsp_t      rsp_o,

  // Status
  output logic                  idle_o,
  output logic                  overflow_o,   // sticky: an update was refused (memory full)
  input  logic                  err_clear_i,  // clears overflow_o
  output logic                  root_valid_o, // the PE root (depth-1 node) exists
  output omu_pkg::word_t        root_word_o,  // the PE root word

  // Counters (cleared by rst_ni and clr_i, not by OpClear)
  output logic [CntW-1:0]       cnt_updates_o,
  output logic [CntW-1:0]       cnt_noops_o,
  output logic [CntW-1:0]       cnt_prunes_o,
  output logic [CntW-1:0]       cnt_expands_o,
  output logic [CntW-1:0]       cnt_refused_o,
  output logic [CntW-1:0]       cnt_busy_o,
  output logic [CntW-1:0]       cnt_rd_words_o,  // bank words read
  output logic [CntW-1:0]       cnt_wr_words_o,  // bank words written
  output logic [RowCntW-1:0]    rows_used_o,  // rows holding nodes, row 0 included
  output logic [RowCntW-1:0]    rows_hwm_o,   // high-water mark of rows_used_o

  // Events: a prune, an expansion, a created path node, a refused update (at most one per
  // cycle), for the simulation event log (omu_pe_tracer); unused by the design.
  output omu_pkg::pe_event_t    event_o
);

  localparam int unsigned NB = omu_pkg::NumBanks;
  localparam int unsigned LW = omu_pkg::LogOddsW;
  localparam int unsigned Levels = omu_pkg::TreeDepth;  // levels 1..16, index = level - 1
  localparam int unsigned SW = RowW + 32;  // slot word: {ptr[RowW-1:0], tags, lo}
  localparam int unsigned KW = 3 * omu_pkg::KeyW;
  // Queue entry: op, key, combined, delta (17 bits), the clamps (L, H), threshold.
  localparam int unsigned QW = 2 + KW + 1 + (LW + 1) + 3 * LW;
  localparam logic [3:0] LeafIdx = 4'(Levels - 1);

  typedef logic [SW-1:0]    sword_t;
  typedef logic [NB*SW-1:0] srow_t;

  typedef enum logic [2:0] {
    StWalk,      // the queue head is decided: walk the cache, read a level, or finish
    StAlloc,     // take one new row per level below the terminal node
    StUp,        // recompute one ancestor per cycle, leaf parent first
    StReadWait,  // rdata holds the word of an OpRead
    StRsp        // response waiting for rsp_ready_i
  } state_e;

  // ---------------------------------------------------------------------------------------
  // Helpers
  // ---------------------------------------------------------------------------------------
  // Index of the child of the depth-`depth` node on the path to `k` (computeChildIdx), i.e.
  // the bank of the depth-(depth+1) node in its row. k is an omu_pkg::key_t as a vector
  // ({z, y, x}; Yosys 0.23 cannot select struct members of a function argument).
  function automatic logic [2:0] key_child(logic [3*omu_pkg::KeyW-1:0] k, logic [3:0] depth);
    logic [3:0] b;
    b = 4'(4'd15 - depth);
    key_child = {1'(k[47:32] >> b), 1'(k[31:16] >> b), 1'(k[15:0] >> b)};
  endfunction

  function automatic logic [1:0] leaf_tag(logic [LW-1:0] lo, logic [LW-1:0] thres);
    leaf_tag = ($signed(lo) >= $signed(thres)) ? omu_pkg::TagOccupied : omu_pkg::TagFree;
  endfunction

  // min(cmax, max(cmin, lo + d)), with cmin <= cmax (a hit or a miss: the clamps).
  function automatic logic [LW-1:0] clamp_add(logic [LW-1:0] lo, logic [LW:0] d,
                                              logic [LW-1:0] cmin, logic [LW-1:0] cmax);
    logic signed [LW+1:0] s;
    s = $signed({{2{lo[LW-1]}}, lo}) + $signed({d[LW], d});
    if (s < $signed({{2{cmin[LW-1]}}, cmin})) clamp_add = cmin;
    else if (s > $signed({{2{cmax[LW-1]}}, cmax})) clamp_add = cmax;
    else clamp_add = s[LW-1:0];
  endfunction

  function automatic omu_pkg::word_t to_word(sword_t s);
    to_word = {32'(s[SW-1:32]), s[31:0]};
  endfunction

  // Word i of a row: an AND-OR select (a variable part-select would be a shifter, and Yosys
  // builds its index with a multiplier).
  function automatic sword_t row_word(srow_t r, logic [2:0] i);
    row_word = '0;
    for (int unsigned b = 0; b < NB; b++) row_word = row_word | ({SW{i == 3'(b)}} & r[b*SW +: SW]);
  endfunction

  // A slot's next row: the row port's words (p1) or the old ones, with the word port's word
  // (pw) in its bank.
  function automatic srow_t row_merge(srow_t old, logic p1, srow_t p1_w, logic pw,
                                      logic [2:0] pw_b, sword_t pw_w);
    row_merge = p1 ? p1_w : old;
    for (int unsigned b = 0; b < NB; b++) begin
      if (pw && pw_b == 3'(b)) row_merge[b*SW +: SW] = pw_w;
    end
  endfunction

  function automatic logic [Levels-1:0] onehot16(logic [3:0] i);
    onehot16 = '0;
    for (int unsigned l = 0; l < Levels; l++) onehot16[l] = (i == 4'(l));
  endfunction

  function automatic logic [3:0] popcount8(logic [NB-1:0] v);
    popcount8 = '0;
    for (int unsigned i = 0; i < NB; i++) popcount8 = popcount8 + 4'(v[i]);
  endfunction

  // ---------------------------------------------------------------------------------------
  // Request queue (the head is the request in progress; popped when it is finished)
  // ---------------------------------------------------------------------------------------
  logic               q_valid, q_pop;
  logic [QW-1:0]      q_in, q_out;
  logic [1:0]         h_op;
  logic [KW-1:0]      hk;
  logic               h_comb;
  logic [LW:0]        h_delta;
  logic [LW-1:0]      h_cmin, h_cmax, h_thres;

  always_comb begin
    if (req_comb_i && req_i.op == omu_pkg::OpUpdate) begin
      q_in = {req_i.op, req_i.key, 1'b1, req_d_i, req_l_i, req_h_i, cfg_occ_thres_i};
    end else begin
      q_in = {req_i.op, req_i.key, 1'b0,
              (req_i.hit ? {cfg_hit_i[LW-1], cfg_hit_i} : {cfg_miss_i[LW-1], cfg_miss_i}),
              cfg_clamp_min_i, cfg_clamp_max_i, cfg_occ_thres_i};
    end
  end

  // The parameters (delta, clamps, threshold: the low 4 x 16 + 1 bits) come from the
  // configuration inputs, which may change while a request waits: sampled at the transfer.
  omu_fifo #(
    .Depth(2),
    .Width(QW),
    .HoldLsb(4 * LW + 1)
  ) u_queue (
    .clk_i,
    .rst_ni,
    .clr_i       (clr_i),
    .in_valid_i  (req_valid_i),
    .in_ready_o  (req_ready_o),
    .in_data_i   (q_in),
    .out_valid_o (q_valid),
    .out_ready_i (q_pop),
    .out_data_o  (q_out),
    .count_o     (),
    .full_o      (),
    .empty_o     ()
  );

  assign h_op    = q_out[QW-1 -: 2];
  assign hk      = q_out[4*LW + 2 +: KW];
  assign h_comb  = q_out[4*LW + 1];
  assign h_delta = q_out[3*LW +: LW + 1];
  assign h_cmin  = q_out[2*LW +: LW];
  assign h_cmax  = q_out[LW +: LW];
  assign h_thres = q_out[0 +: LW];

  // ---------------------------------------------------------------------------------------
  // State
  // ---------------------------------------------------------------------------------------
  state_e state_d, state_q;
  // One flip-flop per datapath enable, loaded with the decode of the next state (EnablesFollow-
  // State_A): decoded from state_q, the enables of the walk and of the walk up are visibly
  // exclusive, and Yosys's share pass then merges their multiplexers and adders into shared
  // cells with muxed inputs, which deepens both paths (as in omu_ray_caster).
  logic               st_walk_q, st_up_q;
  logic [3:0]         lvl_d, lvl_q;       // StAlloc/StUp: index (level - 1) of the node
  logic [3:0]         tidx_d, tidx_q;     // index of the terminal node of the walk
  logic               expand_d, expand_q; // terminal node was pruned: rows below are expanded
  logic [LW-1:0]      tlo_d, tlo_q;       // log-odds of the pruned terminal node
  logic               fill_d, fill_q;     // the bank read data is row fill_row_q of slot fill_idx_q
  logic [3:0]         fill_idx_d, fill_idx_q;
  logic [RowW-1:0]    fill_row_d, fill_row_q;

  logic [RowCntW-1:0] next_unused_d, next_unused_q;
  logic               root_valid_d, root_valid_q;
  sword_t             root_word_d, root_word_q;  // the PE root
  logic               overflow_d, overflow_q;
  omu_pkg::pe_rsp_t   rsp_d, rsp_q;

  logic [CntW-1:0]    cnt_updates_q, cnt_noops_q, cnt_prunes_q, cnt_expands_q, cnt_refused_q;
  logic [CntW-1:0]    cnt_busy_q, cnt_rd_q, cnt_wr_q;
  logic               inc_noop, inc_prune, inc_expand, inc_refused;

  // Path cache (index s = level - 1; slot 0 is unused: the PE root is root_word_q). Every
  // access uses constant slot and bank indices, and selects by one-hot AND-OR trees: the cache
  // is flip-flops with a two-input multiplexer per bit, not a memory with read ports (a
  // variable index would make Yosys build a read port, a mux tree over all slots, per use).
  logic [Levels-1:0]  slot_v_q;            // slot holds a row
  logic [RowW-1:0]    slot_row_q [Levels]; // its row number
  srow_t              slot_w_q [Levels];   // its 8 words
  logic [Levels*NB-1:0] slot_d_q;         // dirty words, slot l at [l*NB +: NB] (one flat
                                           // vector: a single register in simulation)
  logic [Levels-1:0]  slot_dany;           // valid with a dirty word
  logic               slot_clear;          // OpClear: every slot invalid
  srow_t              leaf_r;              // the leaf slot (depth-16 nodes, never with
                                           // children) as read: log-odds only, so its pointer
                                           // and tag flip-flops are removed
  // Row port: a whole row into slot p1_idx (a fill or a new row; p1_wdat) or a change of its
  // valid and dirty bits only (an invalidation). Word port: one word into slot pw_idx, bank
  // pw_bank, marked dirty; on its word it wins over the row port (so do the leaf and parent
  // ports below, which write the leaf slot and slot 14 only). Write-back: the dirty words
  // of the slot wb_sel (one-hot) go to the banks and the slot is clean (the row port wins).
  logic               p1_we, p1_wdat, p1_v;
  logic [3:0]         p1_idx;
  logic [RowW-1:0]    p1_row;
  srow_t              p1_words;
  logic [NB-1:0]      p1_dirty;
  logic               pw_we;
  logic [3:0]         pw_idx;
  logic [2:0]         pw_bank;
  sword_t             pw_word;
  // Leaf port: the log-odds of word lf_bank of the leaf slot (the decision's leaf write). The
  // word port never writes the leaf slot (WordNotLeaf_A).
  logic               lf_we;
  logic [2:0]         lf_bank;
  logic [LW-1:0]      lf_lo;
  // Parent port: W_15's new word lp_new into slot LeafIdx - 1, bank lpw_bank, in the decision
  // cycle (a port of its own rather than the word port: the word port's enables then do not
  // depend on the decision's compares, which Yosys's mapping measured at ~900 LUTs less per
  // PE, docs/pe.md).
  logic               lpw_we;
  logic [2:0]         lpw_bank;
  logic               wb_go;
  logic [Levels-1:0]  wb_sel;
  srow_t              wb_words;
  logic [RowW-1:0]    wb_row;
  logic [NB-1:0]      wb_dirty;

  // Banks
  logic [NB-1:0]      bank_req, bank_we;
  logic [RowW-1:0]    bank_addr;
  omu_pkg::word_t     bank_wdata [NB];
  omu_pkg::word_t     bank_rdata [NB];
  srow_t              rd_row;              // the read data as slot words

  // Prune stack
  logic               stk_push, stk_pop, stk_clear, stk_empty, stk_full;
  logic [RowW-1:0]    stk_push_data, stk_top;
  logic [RowCntW-1:0] stk_count;

  always_comb begin
    for (int unsigned b = 0; b < NB; b++) rd_row[b*SW +: SW] = {bank_rdata[b][32 +: RowW], bank_rdata[b][31:0]};
  end

  // ---------------------------------------------------------------------------------------
  // The walk (StWalk, head is an update or a query): for every level j = l + 1 the word
  // W_j(k) of the path of the head's key k from the slots (level 1: the root register; the
  // slot being filled: the read data), whether it exists and is inner, and whether the slot
  // of level j holds the row its parent points to. The walk reaches level j when every
  // level above is inner and hit; it ends at the first level that is not inner (the
  // terminal: a leaf, a pruned node or a missing node) or whose child row is not cached (a
  // miss: that row is read next).
  // ---------------------------------------------------------------------------------------
  logic               walk_on;
  sword_t             fill_word;          // W_j(k) of the row being filled, from the read data
  sword_t             wv [Levels];        // W_j(k) of the walk (the fill bypassed in)
  logic [2:0]         wc [Levels];        // bank of W_j in its row
  logic [Levels-1:0]  wex, winn, whit, wreach, wterm, wmiss;
  logic [LW-1:0]      t_lo;               // the terminal's log-odds
  logic               t_ex;               // the terminal node exists
  logic [3:0]         t_idx, m_idx;       // terminal index; index of the inner node missed
  logic [RowW-1:0]    m_ptr;              // row to read
  logic               m_dirty;            // the slot of the missed row holds a dirty row
  logic [4:0]         need_rows;
  logic [RowCntW:0]   avail_rows;
  logic               noop;
  logic               refuse;             // the update needs more rows than are free
  logic [LW-1:0]      leaf_lo;            // the terminal's new value (terminal at a leaf)
  logic               leaf_tags;          // the depth-16 word of the walk has child tags
  // The leaf's parent W_15, decided with the leaf (a depth-16 terminal, no fill this cycle)
  logic [1:0]         lp_tag;             // the new leaf's tag
  logic [15:0]        lp_tags;            // W_15's new child tags
  logic               lp_up;              // the new leaf is above W_15's value
  logic               lp_max_ok;          // W_15's new value is max(its value, new leaf)
  logic               lp_prune;           // W_15 would be pruned (then the walk up does it)
  logic               lp_ok;              // W_15 is written in the decision cycle
  logic               lp_same;            // W_15 is unchanged: the update ends here
  logic               lp_gp_same;         // W_14 is unchanged by W_15's new word: ends here
  sword_t             lp_new;             // W_15's new word
  sword_t             lp_par, lp_gp;      // W_15 and W_14 from the slots (no fill bypass)
  logic [LW-1:0]      lp_leaf;            // the leaf's value in its slot
  logic [LW-1:0]      lp_old;             // the leaf's old value (0: new leaf), from its slot
  logic [LW-1:0]      lp_lo;              // the leaf's new value (leaf_lo without the fill)

  assign walk_on = st_walk_q && q_valid &&
                   (h_op == omu_pkg::OpUpdate || h_op == omu_pkg::OpQuery);

  // The path words of the head's key in the slots, W_j(k): one 8-to-1 select per level
  // (row_word of slot j by wc[j]). The walk and the walk up (whose old word and child word
  // they are) each write the same selects inside their own enable, so an idle PE evaluates
  // none of them in simulation (Verilator evaluates every process every cycle); synthesis
  // merges the two identical copies into one (opt_merge) and needs no extra gate for it
  // (docs/simulator-speed.md).
  always_comb begin
    leaf_r = '0;
    for (int unsigned b = 0; b < NB; b++) leaf_r[b*SW +: LW] = slot_w_q[LeafIdx][b*SW +: LW];
    wc[0] = '0;
    for (int unsigned l = 1; l < Levels; l++) wc[l] = key_child(hk, 4'(l));
    for (int unsigned l = 0; l < Levels; l++) slot_dany[l] = slot_v_q[l] && (slot_d_q[l*NB +: NB] != '0);
  end

  always_comb begin
    for (int unsigned l = 0; l < Levels; l++) wv[l] = '0;
    wex = '0;  winn = '0;  whit = '0;  wreach = '0;  wterm = '0;  wmiss = '0;
    t_lo = '0;  t_ex = 1'b0;  t_idx = '0;  m_idx = '0;  m_ptr = '0;  m_dirty = 1'b0;
    need_rows = '0;  avail_rows = '0;  noop = 1'b0;  refuse = 1'b0;  leaf_lo = '0;  leaf_tags = 1'b0;
    fill_word = '0;
    lp_tag = '0;  lp_tags = '0;  lp_up = 1'b0;  lp_max_ok = 1'b0;  lp_prune = 1'b0;  lp_ok = 1'b0;
    lp_same = 1'b0;  lp_gp_same = 1'b0;  lp_new = '0;  lp_par = '0;  lp_gp = '0;  lp_leaf = '0;  lp_old = '0;  lp_lo = '0;
    if (walk_on) begin
      fill_word = row_word(rd_row, key_child(hk, fill_idx_q));
      wv[0]   = root_word_q;
      wex[0]  = root_valid_q;
      whit[0] = 1'b1;
      for (int unsigned l = 1; l < Levels; l++) begin
        if (fill_q && fill_idx_q == 4'(l)) begin
          wv[l]   = fill_word;
          whit[l] = (fill_row_q == wv[l-1][32 +: RowW]);
        end else begin
          wv[l]   = row_word((l == Levels - 1) ? leaf_r : slot_w_q[l], wc[l]);
          whit[l] = slot_v_q[l] && (slot_row_q[l] == wv[l-1][32 +: RowW]);
        end
        wex[l] = (wv[l-1][16 + 2*wc[l] +: 2] != omu_pkg::TagUnknown);
      end
      for (int unsigned l = 0; l < Levels - 1; l++) begin
        winn[l] = wex[l] && (wv[l][31:16] != '0);
      end
      wreach[0] = 1'b1;
      for (int unsigned l = 1; l < Levels; l++) begin
        wreach[l] = wreach[l-1] && winn[l-1] && whit[l];
      end
      avail_rows = (RowCntW+1)'(stk_count) + (RowCntW+1)'(Rows) - (RowCntW+1)'(next_unused_q);
      // Exactly one level ends the walk (WalkEndsOnce_A), so the selects are AND-OR trees, not
      // priority chains; the refusal is decided per level in parallel (need = 15 - l rows).
      for (int unsigned l = 0; l < Levels; l++) begin
        wterm[l] = wreach[l] && !winn[l];
        if (l < Levels - 1) wmiss[l] = wreach[l] && winn[l] && !whit[l+1];
        t_lo   = t_lo | ({LW{wterm[l]}} & wv[l][LW-1:0]);
        t_ex   = t_ex | (wterm[l] && wex[l]);
        t_idx  = t_idx | ({4{wterm[l]}} & 4'(l));
        m_idx  = m_idx | ({4{wmiss[l]}} & 4'(l));
        m_ptr  = m_ptr | ({RowW{wmiss[l]}} & wv[l][32 +: RowW]);
        if (l < Levels - 1) m_dirty = m_dirty | (wmiss[l] && slot_dany[l+1]);
        refuse = refuse | (wterm[l] && ((RowCntW+1)'(Levels - 1 - l) > avail_rows));
      end
      leaf_tags  = (wv[LeafIdx][31:16] != '0);
      need_rows  = 5'(LeafIdx - t_idx);
      // The new value of a depth-16 terminal (used only when the walk ends there).
      leaf_lo = clamp_add(wex[LeafIdx] ? wv[LeafIdx][LW-1:0] : '0, h_delta, h_cmin, h_cmax);
      // The leaf's parent W_15 with the leaf, in the same cycle (used only when the walk ends
      // at a depth-16 leaf; docs/pe.md, "The update, cycle by cycle"). W_15's value M is the
      // max of its existing children (every walk up leaves its words so), so when the leaf is
      // new, does not decrease, or was below M, the new max is max(M, new leaf): one compare
      // after the adder instead of the walk up's tree over the children. W_15 is pruned when
      // its 7 other children are leaves of the new leaf's value; then (and on a decrease of
      // a leaf at M, or with a fill this cycle) the walk up takes W_15 as before.
      // LeafParent_A checks all of it against the walk up's full computation in simulation.
      // All of it from the slots' words (the path words without the fill bypass, which the
      // decision with a fill does not use), so the banks' read data does not reach it.
      lp_par  = row_word(slot_w_q[LeafIdx-1], wc[LeafIdx-1]);
      lp_gp   = row_word(slot_w_q[LeafIdx-2], wc[LeafIdx-2]);
      for (int unsigned b = 0; b < NB; b++) begin
        lp_leaf = lp_leaf | ({LW{wc[LeafIdx] == 3'(b)}} & leaf_r[b*SW +: LW]);
      end
      lp_old  = (lp_par[16 + 2*wc[LeafIdx] +: 2] != omu_pkg::TagUnknown) ? lp_leaf : '0;
      lp_lo   = clamp_add(lp_old, h_delta, h_cmin, h_cmax);
      lp_tag  = leaf_tag(lp_lo, h_thres);
      lp_tags = lp_par[31:16];
      lp_tags[2*wc[LeafIdx] +: 2] = lp_tag;
      lp_up   = $signed(lp_lo) > $signed(lp_par[LW-1:0]);
      lp_new  = {lp_par[SW-1:32], lp_tags, (lp_up ? lp_lo : lp_par[LW-1:0])};
      lp_max_ok = (lp_par[16 + 2*wc[LeafIdx] +: 2] == omu_pkg::TagUnknown) ||
                  $signed(lp_old) < $signed(lp_par[LW-1:0]) || $signed(lp_lo) >= $signed(lp_old);
      lp_prune = 1'b1;
      for (int unsigned i = 0; i < NB; i++) begin
        if (3'(i) != wc[LeafIdx] &&
            (lp_par[16 + 2*i +: 2] == omu_pkg::TagUnknown || lp_par[16 + 2*i +: 2] == omu_pkg::TagInner ||
             leaf_r[i*SW +: LW] != lp_lo)) begin
          lp_prune = 1'b0;
        end
      end
      lp_ok   = !fill_q && lp_max_ok && !lp_prune;
      lp_same = (lp_tags == lp_par[31:16]) && !lp_up;
      // W_14 unchanged (the walk up's predicted stop, pa_same, one level earlier): W_15 stays
      // inner under a tag that says so, and its new value is not above W_14's value (the max
      // of W_14's children; W_15's value does not decrease here). The two compares in
      // parallel, not through the new value.
      lp_gp_same = (lp_gp[16 + 2*wc[LeafIdx-1] +: 2] == omu_pkg::TagInner) &&
                   !(lp_up ? ($signed(lp_lo) > $signed(lp_gp[LW-1:0]))
                           : ($signed(lp_par[LW-1:0]) > $signed(lp_gp[LW-1:0])));
      if (h_comb) begin
        // min(H, max(L, v + D)) == v, without the adder: D = 0 and v inside [L, H], or v at
        // the bound D moves it against.
        noop = t_ex &&
            ((h_delta == '0 && $signed(t_lo) >= $signed(h_cmin) && $signed(t_lo) <= $signed(h_cmax)) ||
             (h_delta[LW] && t_lo == h_cmin) || (!h_delta[LW] && h_delta != '0 && t_lo == h_cmax));
      end else begin
        // OctoMap's early abort (updateNodeRecurs): at the clamp in the update's direction.
        noop = t_ex &&
            ((!h_delta[LW] && ($signed(t_lo) >= $signed(h_cmax))) ||
             ((h_delta[LW] || h_delta == '0) && ($signed(t_lo) <= $signed(h_cmin))));
      end
    end
  end

  // ---------------------------------------------------------------------------------------
  // The walk up, level j = lvl_q + 1 (1..15): the new word of W_j from its children row
  // (slot j, which holds the updated child W_{j+1}) and its old word.
  // ---------------------------------------------------------------------------------------
  logic               up_on;
  sword_t             wr [Levels];    // the path words W_j(k) (as in the walk; zero outside StUp)
  logic [2:0]         up_bank;        // bank of W_j in its row (slot j - 1)
  logic [2:0]         up_cbank;       // bank of W_{j+1} in the children row
  sword_t             up_old;
  logic [NB*LW-1:0]   up_lo;          // log-odds of the children row (slot j)
  logic [RowW-1:0]    up_crow;        // the children row's number
  logic [31:0]        up_child;       // {tags, lo} of W_{j+1}
  logic [1:0]         up_ctag;
  logic [15:0]        up_tags;
  logic               up_all_leaf, up_all_eq, up_prune;
  logic [LW-1:0]      up_max;
  sword_t             up_new;
  logic               up_early;       // unchanged ancestor: stop without writing
  logic               up_lo_same;     // the max of the children is the old value
  logic               up_none_above, up_one_equal;
  // The stop predicted one level up: the parent W_{j-1} (lvl_q >= 1) will be unchanged by the
  // new W_j, i.e. its walk-up cycle would find up_early; then this cycle is the last.
  sword_t             pa_old;         // W_{j-1}
  logic [NB*LW-1:0]   sib_lo;         // log-odds of W_j's row (slot lvl_q, by the write-back
                                      // select, idle in StUp): W_j and its siblings
  logic               pa_none_above, pa_one_equal, pa_same;

  // Max of the existing children: a balanced tree of three levels.
  logic [NB-1:0]      mx_v1;  logic [NB*LW-1:0] mx_l1;
  logic [3:0]         mx_v2;  logic [4*LW-1:0]  mx_l2;
  logic [1:0]         mx_v3;  logic [2*LW-1:0]  mx_l3;

  assign up_on = st_up_q;

  always_comb begin
    up_bank = '0;  up_cbank = '0;  up_old = '0;  up_lo = '0;  up_crow = '0;  up_child = '0;
    up_ctag = '0;
    up_tags = '0;  up_all_leaf = 1'b0;  up_all_eq = 1'b0;  up_prune = 1'b0;  up_max = '0;
    up_new = '0;  up_early = 1'b0;  up_lo_same = 1'b0;  up_none_above = 1'b0;  up_one_equal = 1'b0;
    pa_old = '0;  sib_lo = '0;  pa_none_above = 1'b0;  pa_one_equal = 1'b0;  pa_same = 1'b0;
    mx_v1 = '0;  mx_l1 = '0;  mx_v2 = '0;  mx_l2 = '0;  mx_v3 = '0;  mx_l3 = '0;
    for (int unsigned l = 0; l < Levels; l++) wr[l] = '0;
    if (up_on) begin
      wr[0] = root_word_q;
      for (int unsigned l = 1; l < Levels; l++) begin
        wr[l] = row_word((l == Levels - 1) ? leaf_r : slot_w_q[l], wc[l]);
      end
      up_bank  = (lvl_q == 4'd0) ? 3'd0 : key_child(hk, lvl_q);
      up_cbank = key_child(hk, 4'(lvl_q + 4'd1));
      // Old word and child word: the path words of levels j and j + 1 (wr); the children's
      // log-odds from slot j. One-hot selects by the level.
      for (int unsigned l = 0; l < Levels; l++) begin
        up_old = up_old | ({SW{lvl_q == 4'(l)}} & wr[l]);
        if (l >= 1) begin
          up_child = up_child | ({32{lvl_q + 4'd1 == 4'(l)}} & wr[l][31:0]);
          up_crow  = up_crow | ({RowW{lvl_q + 4'd1 == 4'(l)}} & slot_row_q[l]);
          for (int unsigned i = 0; i < NB; i++) begin
            up_lo[i*LW +: LW] = up_lo[i*LW +: LW] |
                                ({LW{lvl_q + 4'd1 == 4'(l)}} & slot_w_q[l][i*SW +: LW]);
          end
        end
      end
      up_ctag  = (up_child[31:16] != '0) ? omu_pkg::TagInner : leaf_tag(up_child[LW-1:0], h_thres);
      up_tags  = up_old[31:16];
      up_tags[2*up_cbank +: 2] = up_ctag;
      up_all_leaf = 1'b1;
      up_all_eq   = 1'b1;
      for (int unsigned i = 0; i < NB; i++) begin
        if (up_tags[2*i +: 2] == omu_pkg::TagUnknown || up_tags[2*i +: 2] == omu_pkg::TagInner) begin
          up_all_leaf = 1'b0;
        end
        if (up_lo[i*LW +: LW] != up_lo[0 +: LW]) up_all_eq = 1'b0;
        mx_v1[i] = (up_tags[2*i +: 2] != omu_pkg::TagUnknown);
        mx_l1[i*LW +: LW] = up_lo[i*LW +: LW];
      end
      for (int unsigned i = 0; i < 4; i++) begin
        mx_v2[i] = mx_v1[2*i] || mx_v1[2*i+1];
        mx_l2[i*LW +: LW] =
            (!mx_v1[2*i] || (mx_v1[2*i+1] &&
             $signed(mx_l1[(2*i+1)*LW +: LW]) > $signed(mx_l1[2*i*LW +: LW])))
            ? mx_l1[(2*i+1)*LW +: LW] : mx_l1[2*i*LW +: LW];
      end
      for (int unsigned i = 0; i < 2; i++) begin
        mx_v3[i] = mx_v2[2*i] || mx_v2[2*i+1];
        mx_l3[i*LW +: LW] =
            (!mx_v2[2*i] || (mx_v2[2*i+1] &&
             $signed(mx_l2[(2*i+1)*LW +: LW]) > $signed(mx_l2[2*i*LW +: LW])))
            ? mx_l2[(2*i+1)*LW +: LW] : mx_l2[2*i*LW +: LW];
      end
      up_max = (!mx_v3[0] || (mx_v3[1] && $signed(mx_l3[LW +: LW]) > $signed(mx_l3[0 +: LW])))
               ? mx_l3[LW +: LW] : mx_l3[0 +: LW];
      up_prune = up_all_leaf && up_all_eq;
      if (up_prune) begin
        up_new[LW-1:0] = up_lo[0 +: LW];
      end else begin
        up_new = {up_old[SW-1:32], up_tags, up_max};
      end
      // Unchanged (the walk up stops): not pruned, the same tags, and the max of the existing
      // children equal to the old value, i.e. no child above it and one equal to it. Decided
      // from the children in parallel, not through up_max, so the stop is as shallow as the
      // tags; up_new's data path alone goes through the max.
      up_none_above = 1'b1;
      for (int unsigned i = 0; i < NB; i++) begin
        if (mx_v1[i] && $signed(mx_l1[i*LW +: LW]) > $signed(up_old[LW-1:0])) up_none_above = 1'b0;
        if (mx_v1[i] && mx_l1[i*LW +: LW] == up_old[LW-1:0]) up_one_equal = 1'b1;
      end
      up_lo_same = up_none_above && up_one_equal;
      up_early = (lvl_q < tidx_q) && !up_prune && (up_tags == up_old[31:16]) && up_lo_same;
      // The parent's walk-up cycle would see: its old word (unchanged: only slot lvl_q is
      // written now), children W_j's row with W_j's new word. It stops there (up_early) if it
      // is an ancestor above the terminal, W_j stays inner (not pruned now) under a parent
      // tag that already says inner (the same tags; the parent then has an inner child and
      // cannot prune), and the max of its existing children is its old value: no sibling and
      // no child of W_j (W_j's new value is their max) above it, one of them equal to it.
      // Decided from the children and siblings in parallel, not through up_new.
      for (int unsigned l = 0; l < Levels - 1; l++) begin
        pa_old = pa_old | ({SW{lvl_q == 4'(l + 1)}} & wr[l]);
      end
      for (int unsigned i = 0; i < NB; i++) sib_lo[i*LW +: LW] = wb_words[i*SW +: LW];
      pa_none_above = 1'b1;
      for (int unsigned i = 0; i < NB; i++) begin
        if (mx_v1[i] && $signed(mx_l1[i*LW +: LW]) > $signed(pa_old[LW-1:0])) pa_none_above = 1'b0;
        if (mx_v1[i] && mx_l1[i*LW +: LW] == pa_old[LW-1:0]) pa_one_equal = 1'b1;
        if (3'(i) != up_bank && pa_old[16 + 2*i +: 2] != omu_pkg::TagUnknown) begin
          if ($signed(sib_lo[i*LW +: LW]) > $signed(pa_old[LW-1:0])) pa_none_above = 1'b0;
          if (sib_lo[i*LW +: LW] == pa_old[LW-1:0]) pa_one_equal = 1'b1;
        end
      end
      pa_same = (lvl_q != 4'd0) && (lvl_q <= tidx_q) && !up_prune &&
                (pa_old[16 + 2*up_bank +: 2] == omu_pkg::TagInner) && pa_none_above && pa_one_equal;
    end
  end

  // ---------------------------------------------------------------------------------------
  // Control
  // ---------------------------------------------------------------------------------------
  logic [RowW-1:0]    alloc_row;      // row taken in StAlloc
  logic [3:0]         fl_idx;         // OpRead flush: the lowest dirty slot
  logic               fl_any;         // OpRead: some slot is dirty
  logic               rd_in_range;    // OpRead row inside the memory

  always_comb begin
    fl_any = 1'b0;
    fl_idx = '0;
    for (int l = Levels - 1; l >= 1; l--) begin
      if (slot_dany[l]) begin
        fl_any = 1'b1;
        fl_idx = 4'(l);
      end
    end
  end
  assign rd_in_range = ({hk[31:16], hk[15:0]} < 32'(Rows));

  // The write-back select: the slot of a missed level that holds a dirty row (StWalk), the
  // lowest dirty slot before a readback, the slot of a new row (StAlloc, dirty words only).
  // In StUp it selects W_j's row (slot lvl_q) for the walk up's siblings, without writing.
  always_comb begin
    wb_go  = 1'b0;
    wb_sel = '0;
    unique case (state_q)
      StWalk: begin
        if (q_valid && (h_op == omu_pkg::OpUpdate || h_op == omu_pkg::OpQuery) && wmiss != '0 &&
            m_dirty) begin
          wb_go  = 1'b1;
          wb_sel = {wmiss[Levels-2:0], 1'b0};
        end else if (q_valid && h_op == omu_pkg::OpRead && fl_any) begin
          wb_go  = 1'b1;
          wb_sel = onehot16(fl_idx);
        end
      end
      StAlloc: begin
        wb_go  = 1'b1;
        wb_sel = onehot16(lvl_q + 4'd1);
      end
      StUp: wb_sel = onehot16(lvl_q);
      default: ;
    endcase
    wb_words = '0;
    wb_row   = '0;
    wb_dirty = '0;
    // Simulation speed: Verilator evaluates every process in every cycle, so under VERILATOR
    // the select is skipped when no slot is selected. That changes no value (with wb_sel zero
    // the AND-OR gives zero anyway); synthesis sees the select alone (docs/simulator-speed.md).
`ifdef VERILATOR
    if (wb_sel != '0)
`endif
    for (int unsigned l = 1; l < Levels; l++) begin
      wb_words = wb_words | ({NB*SW{wb_sel[l]}} & ((l == Levels - 1) ? leaf_r : slot_w_q[l]));
      wb_row   = wb_row | ({RowW{wb_sel[l]}} & slot_row_q[l]);
      wb_dirty = wb_dirty | ({NB{wb_sel[l] && slot_v_q[l]}} & slot_d_q[l*NB +: NB]);
    end
  end

  always_comb begin
    state_d       = state_q;
    lvl_d         = lvl_q;
    tidx_d        = tidx_q;
    expand_d      = expand_q;
    tlo_d         = tlo_q;
    fill_d        = 1'b0;
    fill_idx_d    = fill_idx_q;
    fill_row_d    = fill_row_q;
    next_unused_d = next_unused_q;
    root_valid_d  = root_valid_q;
    root_word_d   = root_word_q;
    overflow_d    = overflow_q;
    rsp_d         = rsp_q;

    q_pop         = 1'b0;
    bank_req      = '0;
    bank_we       = '0;
    bank_addr     = '0;
    for (int unsigned i = 0; i < NB; i++) bank_wdata[i] = '0;

    stk_push      = 1'b0;
    stk_pop       = 1'b0;
    stk_clear     = 1'b0;
    stk_push_data = '0;
    slot_clear    = 1'b0;

    // Row port: the fill of the read data (StWalk), a new row (StAlloc), an invalidation (StUp)
    p1_we = 1'b0;  p1_wdat = 1'b0;  p1_v = 1'b0;  p1_idx = '0;  p1_row = '0;  p1_dirty = '0;
    if (fill_q) begin
      p1_we = 1'b1;  p1_wdat = 1'b1;  p1_v = 1'b1;  p1_idx = fill_idx_q;  p1_row = fill_row_q;
    end
    // Word port: a parent's new pointer (StAlloc), an ancestor (StUp); leaf port: the leaf,
    // parent port: W_15 (both StWalk)
    pw_we = 1'b0;  pw_idx = '0;  pw_bank = '0;  pw_word = '0;
    lf_we = 1'b0;  lf_bank = '0;  lf_lo = '0;  lpw_we = 1'b0;  lpw_bank = '0;
    // Write-back (one place for its three uses: an eviction before a read, before a new row,
    // and the flush before a readback)

    inc_noop = 1'b0;  inc_prune = 1'b0;  inc_expand = 1'b0;  inc_refused = 1'b0;
    alloc_row = '0;

    if (err_clear_i) overflow_d = 1'b0;

    unique case (state_q)
      StWalk: begin
        if (q_valid) begin
          unique case (h_op)
            omu_pkg::OpUpdate, omu_pkg::OpQuery: begin
              if (wmiss != '0) begin
                if (m_dirty) begin
                  // The slot of the missing level holds another dirty row: write it back
                  // first (its dirty words; wb_go, the write-back select), then read next cycle.
                end else begin
                  bank_req   = '1;
                  bank_addr  = m_ptr;
                  fill_d     = 1'b1;
                  fill_idx_d = m_idx + 4'd1;
                  fill_row_d = m_ptr;
                end
              end else if (h_op == omu_pkg::OpQuery) begin
                rsp_d = '0;
                rsp_d.op = omu_pkg::OpQuery;
                rsp_d.depth = 5'(t_idx) + 5'd1;
                if (t_ex) begin
                  rsp_d.status = leaf_tag(t_lo, h_thres);
                  rsp_d.lo = t_lo;
                end else begin
                  rsp_d.status = omu_pkg::TagUnknown;
                end
                q_pop = 1'b1;
                state_d = StRsp;
              end else if (noop) begin
                inc_noop = 1'b1;
                q_pop = 1'b1;
              end else if (refuse) begin
                inc_refused = 1'b1;
                overflow_d = 1'b1;
                q_pop = 1'b1;
              end else begin
                tidx_d   = t_idx;
                expand_d = t_ex;   // a terminal node that exists above the leaves is pruned
                tlo_d    = t_ex ? t_lo : '0;
                if (t_idx == LeafIdx) begin
                  // The leaf (existing or new, in a cached row or the row being filled): its
                  // new value now (leaf port).
                  lf_we   = 1'b1;
                  lf_bank = wc[LeafIdx];
                  lf_lo   = leaf_lo;
                  if (lp_ok) begin
                    // And its parent W_15 (parent port), unless unchanged. The update ends here
                    // if W_15 or W_14 is unchanged; else the walk up goes on at W_14.
                    if (!lp_same) begin
                      lpw_we   = 1'b1;
                      lpw_bank = wc[LeafIdx-1];
                    end
                    if (lp_same || lp_gp_same) begin
                      q_pop = 1'b1;
                    end else begin
                      lvl_d   = LeafIdx - 4'd2;
                      state_d = StUp;
                    end
                  end else begin
                    lvl_d   = LeafIdx - 4'd1;
                    state_d = StUp;
                  end
                end else begin
                  lvl_d   = t_idx;
                  state_d = StAlloc;
                end
              end
            end
            omu_pkg::OpRead: begin
              if (fl_any) begin
                // Flush: the banks must hold every cached word before a readback (wb_go).
              end else if ({hk[31:16], hk[15:0]} == 32'd0 && hk[34:32] == 3'd0) begin
                rsp_d = '0;
                rsp_d.op = omu_pkg::OpRead;
                rsp_d.word = to_word(root_word_q);
                q_pop = 1'b1;
                state_d = StRsp;
              end else begin
                if (rd_in_range) begin
                  bank_req[hk[34:32]] = 1'b1;
                  bank_addr = RowW'({hk[31:16], hk[15:0]});
                end
                state_d = StReadWait;
              end
            end
            default: begin  // OpClear
              stk_clear     = 1'b1;
              slot_clear    = 1'b1;
              next_unused_d = RowCntW'(1);
              root_valid_d  = 1'b0;
              root_word_d   = '0;
              overflow_d    = 1'b0;
              q_pop         = 1'b1;
            end
          endcase
        end
      end

      StAlloc: begin
        // Level lvl_q + 1 (the terminal down to depth 15): a new row for its children, in
        // slot lvl_q + 1; the row it replaces there is written back (dirty words) meanwhile.
        if (!stk_empty) begin
          alloc_row = stk_top;
          stk_pop = 1'b1;
        end else begin
          alloc_row = next_unused_q[RowW-1:0];
          next_unused_d = next_unused_q + RowCntW'(1);
        end
        inc_expand = expand_q;
        // The new row: 8 leaves of the pruned value (expansion) or 8 empty words (new path),
        // every word dirty; in the leaf row the path's leaf gets its new value now.
        p1_we = 1'b1;  p1_wdat = 1'b1;  p1_v = 1'b1;  p1_idx = lvl_q + 4'd1;  p1_row = alloc_row;
        p1_dirty = '1;
        // W_j gets the new row; an expanded node gets 8 leaf children of its value.
        if (lvl_q == 4'd0) begin
          root_word_d = '0;
          root_word_d[32 +: RowW] = alloc_row;
          if (expand_q) begin
            root_word_d[31:16] = {NB{leaf_tag(tlo_q, h_thres)}};
            root_word_d[LW-1:0] = tlo_q;
          end
        end else begin
          pw_we   = 1'b1;
          pw_idx  = lvl_q;
          pw_bank = key_child(hk, lvl_q);
          pw_word = {alloc_row, (expand_q ? {NB{leaf_tag(tlo_q, h_thres)}} : 16'h0),
                     (expand_q ? tlo_q : LW'(0))};
        end
        if (lvl_q == LeafIdx - 4'd1) begin
          state_d = StUp;
        end else begin
          lvl_d = lvl_q + 4'd1;
        end
      end

      StUp: begin
        if (!up_early) begin
          if (lvl_q == 4'd0) begin
            root_valid_d = 1'b1;
            root_word_d  = up_new;
          end else begin
            pw_we   = 1'b1;
            pw_idx  = lvl_q;
            pw_bank = up_bank;
            pw_word = up_new;
          end
        end
        if (up_prune) begin
          // The children row is freed: off the cache unwritten, onto the stack.
          stk_push = 1'b1;
          stk_push_data = up_crow;
          inc_prune = 1'b1;
          p1_we = 1'b1;  p1_idx = lvl_q + 4'd1;  p1_v = 1'b0;  p1_dirty = '0;
        end
        if (up_early || pa_same || lvl_q == 4'd0) begin
          q_pop = 1'b1;
          state_d = StWalk;
        end else begin
          lvl_d = lvl_q - 4'd1;
        end
      end

      StReadWait: begin
        rsp_d = '0;
        rsp_d.op = omu_pkg::OpRead;
        if (rd_in_range) begin
          rsp_d.word = bank_rdata[hk[34:32]];
        end
        q_pop = 1'b1;
        state_d = StRsp;
      end

      StRsp: begin
        if (rsp_ready_i) state_d = StWalk;
      end

      default: state_d = StWalk;
    endcase

    if (wb_go) begin
      bank_addr = wb_row;
      bank_req  = wb_dirty;
      bank_we   = wb_dirty;
      for (int unsigned b = 0; b < NB; b++) bank_wdata[b] = to_word(wb_words[b*SW +: SW]);
    end
  end

  // The row port's words: the read data (a fill) or a new row (StAlloc; the two never meet).
  always_comb begin
    if (fill_q) begin
      p1_words = rd_row;
    end else begin
      for (int unsigned b = 0; b < NB; b++) begin
        p1_words[b*SW +: SW] = {RowW'(0), 16'h0, (expand_q ? tlo_q : LW'(0))};
        if (lvl_q == LeafIdx - 4'd1 && key_child(hk, LeafIdx) == 3'(b)) begin
          p1_words[b*SW +: SW] = {RowW'(0), 16'h0, clamp_add(tlo_q, h_delta, h_cmin, h_cmax)};
        end
      end
    end
  end


  assign rsp_valid_o  = (state_q == StRsp);
  assign rsp_o        = rsp_q;
  assign idle_o       = (state_q == StWalk) && !q_valid;
  assign overflow_o   = overflow_q;
  assign root_valid_o = root_valid_q;
  assign root_word_o  = to_word(root_word_q);
  assign rows_used_o  = next_unused_q - stk_count;
  assign rows_hwm_o   = next_unused_q;
  assign cnt_updates_o = cnt_updates_q;
  assign cnt_noops_o   = cnt_noops_q;
  assign cnt_prunes_o  = cnt_prunes_q;
  assign cnt_expands_o = cnt_expands_q;
  assign cnt_refused_o = cnt_refused_q;
  assign cnt_busy_o    = cnt_busy_q;
  assign cnt_rd_words_o = cnt_rd_q;
  assign cnt_wr_words_o = cnt_wr_q;

  // ---------------------------------------------------------------------------------------
  // Registers
  // ---------------------------------------------------------------------------------------
  logic inc_update, busy;
  assign inc_update = req_valid_i && req_ready_o && (req_i.op == omu_pkg::OpUpdate);
  assign busy = (state_q != StWalk) || q_valid;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q       <= StWalk;
      st_walk_q     <= 1'b1;
      st_up_q       <= 1'b0;
      lvl_q         <= '0;
      tidx_q        <= '0;
      expand_q      <= 1'b0;
      tlo_q         <= '0;
      fill_q        <= 1'b0;
      fill_idx_q    <= '0;
      fill_row_q    <= '0;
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
      cnt_rd_q      <= '0;
      cnt_wr_q      <= '0;
    end else if (clr_i) begin
      state_q       <= StWalk;
      st_walk_q     <= 1'b1;
      st_up_q       <= 1'b0;
      lvl_q         <= '0;
      tidx_q        <= '0;
      expand_q      <= 1'b0;
      tlo_q         <= '0;
      fill_q        <= 1'b0;
      fill_idx_q    <= '0;
      fill_row_q    <= '0;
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
      cnt_rd_q      <= '0;
      cnt_wr_q      <= '0;
    end else begin
      state_q       <= state_d;
      st_walk_q     <= (state_d == StWalk);
      st_up_q       <= (state_d == StUp);
      lvl_q         <= lvl_d;
      tidx_q        <= tidx_d;
      expand_q      <= expand_d;
      tlo_q         <= tlo_d;
      fill_q        <= fill_d;
      fill_idx_q    <= fill_idx_d;
      fill_row_q    <= fill_row_d;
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
      if (busy)        cnt_busy_q    <= cnt_busy_q + CntW'(1);
      if (bank_req != '0) begin
        cnt_rd_q <= cnt_rd_q + CntW'(popcount8(bank_req & ~bank_we));
        cnt_wr_q <= cnt_wr_q + CntW'(popcount8(bank_we));
      end
    end
  end

  // Slot valid and dirty bits (reset); row numbers and words (no reset: read only when valid).
  // Per word: the word port wins over the row port, which wins over a write-back's clean.
  // Each slot's words are written as one row (the words not written keep their value): in
  // simulation one delayed write per slot, not one per word; the same flip-flops and enables.
  logic [Levels-1:0] pw_hit, p1_hit, p1_whit;
  always_comb begin
    for (int unsigned l = 0; l < Levels; l++) begin
      pw_hit[l]  = pw_we && pw_idx == 4'(l);
      p1_hit[l]  = p1_we && p1_idx == 4'(l);
      p1_whit[l] = p1_wdat && p1_idx == 4'(l);
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      slot_v_q <= '0;
      slot_d_q <= '0;
    end else if (clr_i || slot_clear) begin
      slot_v_q <= '0;
      slot_d_q <= '0;
    end else if (pw_we || lf_we || lpw_we || p1_we || wb_go) begin
      for (int unsigned l = 1; l < Levels; l++) begin
        if (p1_hit[l]) slot_v_q[l] <= p1_v;
        for (int unsigned b = 0; b < NB; b++) begin
          if ((l == Levels - 1) ? (lf_we && lf_bank == 3'(b)) :
              ((pw_hit[l] && pw_bank == 3'(b)) || (l == Levels - 2 && lpw_we && lpw_bank == 3'(b)))) begin
            slot_d_q[l*NB + b] <= 1'b1;
          end else if (p1_hit[l]) begin
            slot_d_q[l*NB + b] <= p1_dirty[b];
          end else if (wb_go && wb_sel[l]) begin
            slot_d_q[l*NB + b] <= 1'b0;
          end
        end
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (pw_we || lf_we || lpw_we || p1_wdat) begin
      for (int unsigned l = 1; l < Levels; l++) begin
        if (p1_whit[l]) slot_row_q[l] <= p1_row;
        if (l == Levels - 1) begin
          if (lf_we || p1_whit[l]) begin
            slot_w_q[l] <= row_merge(slot_w_q[l], p1_whit[l], p1_words, lf_we, lf_bank,
                                     {RowW'(0), 16'h0, lf_lo});
          end
        end else if (l == Levels - 2) begin
          if (pw_hit[l] || lpw_we || p1_whit[l]) begin
            slot_w_q[l] <= row_merge(slot_w_q[l], p1_whit[l], p1_words, pw_hit[l] || lpw_we,
                                     lpw_we ? lpw_bank : pw_bank, lpw_we ? lp_new : pw_word);
          end
        end else if (pw_hit[l] || p1_whit[l]) begin
          slot_w_q[l] <= row_merge(slot_w_q[l], p1_whit[l], p1_words, pw_hit[l], pw_bank, pw_word);
        end
      end
    end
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
      event_o.depth = 5'(lvl_q) + 5'd1;
      event_o.row   = 32'(alloc_row);
      event_o.value = expand_q ? tlo_q : '0;
    end else if (inc_prune) begin
      event_o.valid = 1'b1;
      event_o.kind  = omu_pkg::EvPrune;
      event_o.depth = 5'(lvl_q) + 5'd1;
      event_o.row   = 32'(stk_push_data);
      event_o.value = up_new[LW-1:0];
    end else if (inc_refused) begin
      event_o.valid = 1'b1;
      event_o.kind  = omu_pkg::EvRefuse;
      event_o.depth = 5'(t_idx) + 5'd1;
      event_o.row   = 32'(need_rows);
    end
  end

  // ---------------------------------------------------------------------------------------
  // Assertions
  // ---------------------------------------------------------------------------------------
`ifndef SYNTHESIS
  // Checks of the cache, evaluated in simulation only.
  logic fill_ptr_ok, p1_row_unique, fill_slot_clean, fill_leaf_plain;
  always_comb begin
    fill_leaf_plain = 1'b1;
    fill_slot_clean = 1'b1;
    fill_ptr_ok = 1'b1;
    p1_row_unique = 1'b1;
    if (fill_q) begin  // evaluated only where the assertions below use them
      for (int unsigned b = 0; b < NB; b++) begin
        if (bank_rdata[b][63:LW] != '0) fill_leaf_plain = 1'b0;
      end
      fill_slot_clean = !slot_v_q[fill_idx_q] || slot_d_q[fill_idx_q*NB +: NB] == '0;
      for (int unsigned b = 0; b < NB; b++) begin
        if (bank_rdata[b][63:32] >= 32'(Rows)) fill_ptr_ok = 1'b0;
      end
    end
    if (p1_wdat) begin
      for (int unsigned l = 1; l < Levels; l++) begin
        if (4'(l) != p1_idx && slot_v_q[l] && slot_row_q[l] == p1_row) p1_row_unique = 1'b0;
      end
    end
  end
  // LeafParent_A: W_15 after the leaf write, computed as the walk up does (the max over the
  // existing children, the prune, the unchanged test), and W_14 with that new W_15.
  logic               lp_chk_ok, lp_cv, lp_gv, lp_call_leaf, lp_call_eq;
  logic [LW-1:0]      lp_clo [NB];
  logic [LW-1:0]      lp_cmax, lp_gmax, lp_glo;
  sword_t             lp_cnew;
  always_comb begin
    lp_chk_ok = 1'b1;
    lp_cv = 1'b0;  lp_gv = 1'b0;  lp_call_leaf = 1'b1;  lp_call_eq = 1'b1;
    lp_cmax = '0;  lp_gmax = '0;  lp_glo = '0;  lp_cnew = '0;
    for (int unsigned i = 0; i < NB; i++) lp_clo[i] = '0;
    if (lf_we && lp_ok) begin  // evaluated only where LeafParent_A looks
      for (int unsigned i = 0; i < NB; i++) begin
        lp_clo[i] = (3'(i) == wc[LeafIdx]) ? leaf_lo : leaf_r[i*SW +: LW];
        if (lp_tags[2*i +: 2] == omu_pkg::TagUnknown || lp_tags[2*i +: 2] == omu_pkg::TagInner) lp_call_leaf = 1'b0;
        if (lp_clo[i] != lp_clo[0]) lp_call_eq = 1'b0;
        if (lp_tags[2*i +: 2] != omu_pkg::TagUnknown && (!lp_cv || $signed(lp_clo[i]) > $signed(lp_cmax))) begin
          lp_cmax = lp_clo[i];
          lp_cv = 1'b1;
        end
      end
      lp_cnew = {wv[LeafIdx-1][SW-1:32], lp_tags, lp_cmax};
      for (int unsigned i = 0; i < NB; i++) begin
        lp_glo = (3'(i) == wc[LeafIdx-1]) ? lp_cmax : slot_w_q[LeafIdx-1][i*SW +: LW];
        if (wv[LeafIdx-2][16 + 2*i +: 2] != omu_pkg::TagUnknown && (!lp_gv || $signed(lp_glo) > $signed(lp_gmax))) begin
          lp_gmax = lp_glo;
          lp_gv = 1'b1;
        end
      end
      if (!lp_cv || (lp_call_leaf && lp_call_eq) || lp_cnew != lp_new ||
          lp_same != (lp_cnew == wv[LeafIdx-1])) begin
        lp_chk_ok = 1'b0;
      end
      if (!lp_same && lp_gp_same != (wv[LeafIdx-2][16 + 2*wc[LeafIdx-1] +: 2] == omu_pkg::TagInner &&
                                     lp_gmax == wv[LeafIdx-2][LW-1:0])) begin
        lp_chk_ok = 1'b0;
      end
    end
  end
  `OMU_ASSERT(FillPtrInRange_A, fill_q |-> fill_ptr_ok)
  // Depth-16 nodes have no children: a leaf row from the banks has zero pointers and tags
  // (the leaf slot keeps their log-odds only).
  `OMU_ASSERT(FillLeafRowPlain_A, fill_q && fill_idx_q == LeafIdx |-> fill_leaf_plain)
  `OMU_ASSERT(SlotRowUnique_A, p1_wdat && p1_v && !slot_clear |-> p1_row_unique)
  // The word port writes a slot that holds a row, or the row the row port fills meanwhile.
  `OMU_ASSERT(WordIntoValidSlot_A, pw_we && !slot_clear |->
                                   pw_idx != '0 && (slot_v_q[pw_idx] || (p1_wdat && p1_v && p1_idx == pw_idx)))
  `OMU_ASSERT(WordNotLeaf_A, pw_we |-> pw_idx != LeafIdx)
  // The parent port writes W_15 into the slot of depth-15 nodes, which holds a row, in a cycle
  // without a word-port write.
  `OMU_ASSERT(ParentIntoValidSlot_A, lpw_we && !slot_clear |-> slot_v_q[LeafIdx-1] && !pw_we)
  // The leaf port writes the leaf slot when it holds a row, or the row being filled into it.
  `OMU_ASSERT(LeafIntoValidSlot_A, lf_we && !slot_clear |->
                                   slot_v_q[LeafIdx] || (p1_wdat && p1_v && p1_idx == LeafIdx))
  // The leaf's parent written with the leaf: the word, the end of the update and the level
  // the walk up goes on at are those of the walk up's own computation over the children.
  `OMU_ASSERT(LeafParent_A, lf_we && lp_ok |-> lp_chk_ok)
  `OMU_ASSERT(WriteBackOneSlot_A, wb_go |-> $onehot(wb_sel) && !wb_sel[0])
  // A row is read into a slot only when the slot's previous row has been written back.
  `OMU_ASSERT(FillIntoCleanSlot_A, fill_q |-> fill_slot_clean)
`endif
  `OMU_ASSERT_INIT(RowsRange_A, Rows >= 2 && Rows <= (1 << 30))
  `OMU_ASSERT(ReqStable_A, req_valid_i && !req_ready_o && !clr_i |=>
                           req_valid_i && $stable(req_i) && $stable(req_comb_i))
  `OMU_ASSERT(ReqCombStable_A, req_valid_i && !req_ready_o && !clr_i && req_comb_i |=>
                               $stable({req_d_i, req_l_i, req_h_i}))
  `OMU_ASSERT(RspStable_A, rsp_valid_o && !rsp_ready_i && !clr_i |=>
                           rsp_valid_o && $stable(rsp_o))
  `OMU_ASSERT(CombBoundsOrdered_A, req_valid_i && req_comb_i && req_i.op == omu_pkg::OpUpdate |->
                                   $signed(req_l_i) <= $signed(req_h_i))
  // The walk ends exactly once: at a terminal node or at the first row not cached.
  `OMU_ASSERT(WalkEndsOnce_A, walk_on |-> $onehot({wterm, wmiss}))
  `OMU_ASSERT(DescendPtrInRange_A, walk_on && wmiss != '0 |-> m_ptr != '0 && 32'(m_ptr) < 32'(Rows))
  `OMU_ASSERT(LeafHasNoChildren_A, walk_on && wreach[LeafIdx] && wex[LeafIdx] |-> !leaf_tags)
  // Only an update or a query reads a row into the cache, and it finishes in StWalk.
  `OMU_ASSERT(FillOnlyInWalk_A, fill_q |-> walk_on)
  `OMU_ASSERT(PopOnlyValid_A, q_pop |-> q_valid)
  `OMU_ASSERT(NextUnusedInRange_A, next_unused_q >= RowCntW'(1) && next_unused_q <= RowCntW'(Rows))
  `OMU_ASSERT(AllocHasRow_A, state_q == StAlloc |-> !stk_empty || next_unused_q < RowCntW'(Rows))
  `OMU_ASSERT(NoStackOverflow_A, stk_push |-> !stk_full)
  `OMU_ASSERT(EnablesFollowState_A, st_walk_q == (state_q == StWalk) && st_up_q == (state_q == StUp))
  `OMU_ASSERT(UpLevelInRange_A, state_q == StUp |-> lvl_q < LeafIdx)
  `OMU_ASSERT(UpHasChildren_A, state_q == StUp |-> slot_v_q[lvl_q + 4'd1])
  // The three event sources are exclusive (one state each), so no event is lost.
  `OMU_ASSERT(OneEventPerCycle_A, $onehot0({state_q == StAlloc, inc_prune, inc_refused}))

endmodule : omu_pe
