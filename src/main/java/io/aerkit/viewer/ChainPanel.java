package io.aerkit.viewer;

import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;

import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JMenuItem;
import javax.swing.JPanel;
import javax.swing.JPopupMenu;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.ListSelectionModel;
import javax.swing.table.AbstractTableModel;
import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.util.List;
import java.util.function.Consumer;

/**
 * The filter chain: a table of stages (enabled check box, label, output rate), buttons to add a
 * filter found by plug-in discovery, remove, move up or down, reset its state or its parameters,
 * and the selected stage's parameter controls. Structure changes go to the playback thread
 * ({@link Player#edit}); the table is refreshed when they are done.
 */
final class ChainPanel extends JPanel {
    private final Player player;
    private final FilterRegistry registry;
    private final Consumer<String> errors;
    private final StageModel model = new StageModel();
    private final JTable table = new JTable(model);
    private final JScrollPane paramScroll = new JScrollPane();
    private List<FilterChain.Stage> stages = List.of();
    private List<Snapshot.StageStat> stats = List.of();

    ChainPanel(Player player, FilterRegistry registry, Consumer<String> errors) {
        super(new BorderLayout());
        this.player = player;
        this.registry = registry;
        this.errors = errors;
        setBorder(BorderFactory.createTitledBorder("Filter chain"));
        table.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        table.getColumnModel().getColumn(0).setMaxWidth(40);
        table.getSelectionModel().addListSelectionListener(e -> { if (!e.getValueIsAdjusting()) showParameters(); });
        JScrollPane tableScroll = new JScrollPane(table);
        tableScroll.setPreferredSize(new Dimension(300, 150));

        JButton add = new JButton("Add");
        add.setToolTipText("Add a filter at the end of the chain");
        add.addActionListener(e -> addMenu().show(add, 0, add.getHeight()));
        JButton remove = button("Remove", "Remove the selected filter", () -> withSelected(i -> player.edit(c -> c.remove(i), () -> refresh(Math.min(i, stages.size() - 2)))));
        JButton up = button("Up", "Move the selected filter earlier", () -> withSelected(i -> { if (i > 0) player.edit(c -> c.move(i, i - 1), () -> refresh(i - 1)); }));
        JButton down = button("Down", "Move the selected filter later", () -> withSelected(i -> { if (i < stages.size() - 1) player.edit(c -> c.move(i, i + 1), () -> refresh(i + 1)); }));
        JButton reset = button("Reset", "Clear the selected filter's state (keeps parameters)", () -> withSelected(i -> player.resetStage(stages.get(i))));
        JButton defaults = button("Defaults", "Set the selected filter's parameters back to their defaults", () -> withSelected(i -> {
            stages.get(i).filter().parameters().resetAll();
            showParameters();
        }));
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.LEFT, 2, 2));
        for (JButton b : new JButton[]{add, remove, up, down, reset, defaults}) buttons.add(b);

        JPanel top = new JPanel(new BorderLayout());
        top.add(tableScroll, BorderLayout.CENTER);
        top.add(buttons, BorderLayout.SOUTH);
        JSplitPane split = new JSplitPane(JSplitPane.VERTICAL_SPLIT, top, paramScroll);
        split.setResizeWeight(0.35);
        add(split, BorderLayout.CENTER);
        setPreferredSize(new Dimension(360, 500));
    }

    private static JButton button(String text, String tip, Runnable r) {
        JButton b = new JButton(text);
        b.setToolTipText(tip);
        b.setMargin(new java.awt.Insets(2, 6, 2, 6));
        b.addActionListener(e -> r.run());
        return b;
    }

    private void withSelected(java.util.function.IntConsumer op) {
        int i = table.getSelectedRow();
        if (i >= 0 && i < stages.size()) op.accept(i);
    }

    private JPopupMenu addMenu() {
        JPopupMenu m = new JPopupMenu();
        for (FilterRegistry.Entry e : registry.entries()) {
            JMenuItem item = new JMenuItem(e.name());
            item.setToolTipText(e.description());
            item.addActionListener(a -> player.edit(c -> c.add(e.create()), () -> refresh(stages.size())));
            m.add(item);
        }
        for (String p : registry.problems()) {
            JMenuItem item = new JMenuItem("(not loaded) " + p);
            item.setEnabled(false);
            m.add(item);
        }
        return m;
    }

    /** Re-reads the chain's stages and selects row {@code select} (when valid). */
    void refresh(int select) {
        stages = player.chain().stages();
        model.fireTableDataChanged();
        if (select >= 0 && select < stages.size()) table.setRowSelectionInterval(select, select);
        else showParameters();
    }

    void refresh() { refresh(table.getSelectedRow()); }

    /** Updates the rate column from a snapshot. */
    void showStats(List<Snapshot.StageStat> s) {
        stats = s;
        if (!stages.isEmpty()) model.fireTableRowsUpdated(0, stages.size() - 1);
    }

    private void showParameters() {
        int i = table.getSelectedRow();
        if (i < 0 || i >= stages.size()) {
            paramScroll.setViewportView(null);
            return;
        }
        FilterChain.Stage s = stages.get(i);
        JPanel p = new JPanel(new BorderLayout());
        javax.swing.JLabel title = new javax.swing.JLabel("<html><body style='width:260px'><b>" + s.label() + "</b>: "
                + s.filter().description().replace("&", "&amp;").replace("<", "&lt;") + "</body></html>");
        title.setBorder(BorderFactory.createEmptyBorder(4, 4, 4, 4));
        p.add(title, BorderLayout.NORTH);
        p.add(new ParameterPanel(s.filter().parameters().list(), errors, () -> player.resetStage(s)), BorderLayout.CENTER);
        JPanel holder = new WidthTrackingPanel();
        holder.add(p, BorderLayout.NORTH);
        paramScroll.setViewportView(holder);
    }

    /** Fits the parameter controls to the scroll pane's width (scrolls vertically only). */
    private static final class WidthTrackingPanel extends JPanel implements javax.swing.Scrollable {
        WidthTrackingPanel() { super(new BorderLayout()); }
        @Override public Dimension getPreferredScrollableViewportSize() { return getPreferredSize(); }
        @Override public int getScrollableUnitIncrement(java.awt.Rectangle r, int o, int d) { return 16; }
        @Override public int getScrollableBlockIncrement(java.awt.Rectangle r, int o, int d) { return r.height; }
        @Override public boolean getScrollableTracksViewportWidth() { return true; }
        @Override public boolean getScrollableTracksViewportHeight() { return false; }
    }

    private final class StageModel extends AbstractTableModel {
        @Override public int getRowCount() { return stages.size(); }
        @Override public int getColumnCount() { return 3; }

        @Override
        public String getColumnName(int c) { return c == 0 ? "On" : c == 1 ? "Filter" : "Out (ev/s)"; }

        @Override
        public Class<?> getColumnClass(int c) { return c == 0 ? Boolean.class : String.class; }

        @Override
        public boolean isCellEditable(int r, int c) { return c == 0; }

        @Override
        public Object getValueAt(int r, int c) {
            FilterChain.Stage s = stages.get(r);
            if (c == 0) return s.enabled();
            if (c == 1) return s.label();
            for (Snapshot.StageStat st : stats) {
                if (st.label().equals(s.label())) return StatusBar.rate(st.outRate());
            }
            return "";
        }

        @Override
        public void setValueAt(Object v, int r, int c) {
            if (c == 0) stages.get(r).setEnabled((Boolean) v);
        }
    }
}
