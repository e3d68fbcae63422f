package io.aerkit.viewer;

import io.aerkit.pipeline.Parameter;

import javax.swing.BorderFactory;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.JTextField;
import javax.swing.SpinnerNumberModel;
import java.awt.BorderLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.List;
import java.util.Locale;
import java.util.function.Consumer;

/**
 * Controls generated from parameter descriptors: a spinner (and a slider when the range is small
 * enough to be useful) for numbers, a check box for booleans, a combo box for choices and a text
 * field for strings; the unit is shown after the control and the description, range and default
 * in the tooltip. Values are set on the live parameter at once; filters read them at the next packet.
 */
final class ParameterPanel extends JPanel {
    /** Largest int/long range given a slider: beyond it one slider step would be too coarse. */
    private static final long SLIDER_SPAN = 10_000;
    private final Consumer<String> errors;
    /** Runs after a structural parameter changed: such a value takes effect at the filter's reset. */
    private final Runnable structuralChanged;

    ParameterPanel(List<Parameter> params, Consumer<String> errors, Runnable structuralChanged) {
        super(new GridBagLayout());
        this.errors = errors;
        this.structuralChanged = structuralChanged;
        setBorder(BorderFactory.createEmptyBorder(4, 4, 4, 4));
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(2, 2, 2, 2);
        c.anchor = GridBagConstraints.WEST;
        int row = 0;
        for (Parameter p : params) {
            String tip = "<html><b>" + p.qualifiedName() + "</b>: " + escape(p.description()) + "<br>range " + escape(p.rangeAsString())
                    + (p.unit().isEmpty() ? "" : " " + escape(p.unit())) + ", default " + escape(p.defaultAsString())
                    + (p.structural() ? "<br>takes effect at reset: a change here restarts the filter" : "") + "</html>";
            JLabel name = new JLabel(p.name());
            name.setToolTipText(tip);
            JComponent control = control(p);
            setTipDeep(control, tip);
            c.gridy = row++;
            c.gridx = 0; c.weightx = 0; c.fill = GridBagConstraints.NONE;
            add(name, c);
            c.gridx = 1; c.weightx = 1; c.fill = GridBagConstraints.HORIZONTAL;
            add(control, c);
            c.gridx = 2; c.weightx = 0; c.fill = GridBagConstraints.NONE;
            add(new JLabel(p.unit()), c);
        }
        if (params.isEmpty()) add(new JLabel("no parameters"), c);
    }

    private static void setTipDeep(JComponent c, String tip) {
        c.setToolTipText(tip);
        for (java.awt.Component child : c.getComponents()) if (child instanceof JComponent j) setTipDeep(j, tip);
    }

    private static String escape(String s) { return s.replace("&", "&amp;").replace("<", "&lt;"); }

    private void apply(Parameter p, String value) {
        try {
            String before = p.valueAsString();
            p.setFromString(value);
            errors.accept(null);
            if (p.structural() && !before.equals(p.valueAsString())) structuralChanged.run();
        } catch (IllegalArgumentException e) {
            errors.accept(e.getMessage());
        }
    }

    private JComponent control(Parameter p) {
        return switch (p.type()) {
            case BOOLEAN -> {
                JCheckBox b = new JCheckBox();
                b.setSelected(Boolean.parseBoolean(p.valueAsString()));
                b.addActionListener(e -> apply(p, Boolean.toString(b.isSelected())));
                yield b;
            }
            case CHOICE -> {
                JComboBox<String> box = new JComboBox<>(((Parameter.ChoiceParam) p).choices().toArray(new String[0]));
                box.setSelectedItem(p.valueAsString());
                box.addActionListener(e -> apply(p, (String) box.getSelectedItem()));
                yield box;
            }
            case STRING -> {
                JTextField f = new JTextField(p.valueAsString(), 12);
                f.addActionListener(e -> apply(p, f.getText()));
                f.addFocusListener(new java.awt.event.FocusAdapter() {
                    @Override public void focusLost(java.awt.event.FocusEvent e) { apply(p, f.getText()); }
                });
                yield f;
            }
            case INT -> {
                Parameter.IntParam ip = (Parameter.IntParam) p;
                yield integral(p, ip.get(), ip.min(), ip.max());
            }
            case LONG -> {
                Parameter.LongParam lp = (Parameter.LongParam) p;
                yield integral(p, lp.get(), lp.min(), lp.max());
            }
            case DOUBLE -> real((Parameter.DoubleParam) p);
        };
    }

    private JComponent integral(Parameter p, long value, long min, long max) {
        SpinnerNumberModel m = new SpinnerNumberModel(Long.valueOf(value), Long.valueOf(min), Long.valueOf(max), Long.valueOf(1));
        JSpinner spinner = new JSpinner(m);
        ((JSpinner.DefaultEditor) spinner.getEditor()).getTextField().setColumns(7);
        if (max - min > SLIDER_SPAN || min < Integer.MIN_VALUE || max > Integer.MAX_VALUE) {
            spinner.addChangeListener(e -> apply(p, m.getNumber().toString()));
            return spinner;
        }
        JSlider slider = new JSlider((int) min, (int) max, (int) value);
        boolean[] syncing = {false};
        slider.addChangeListener(e -> {
            if (syncing[0]) return;
            syncing[0] = true;
            m.setValue((long) slider.getValue());
            syncing[0] = false;
        });
        spinner.addChangeListener(e -> {
            apply(p, m.getNumber().toString());
            if (syncing[0]) return;
            syncing[0] = true;
            slider.setValue(m.getNumber().intValue());
            syncing[0] = false;
        });
        return pair(slider, spinner);
    }

    private JComponent real(Parameter.DoubleParam p) {
        double span = p.max() - p.min();
        double step = Double.isFinite(span) && span > 0 ? Math.pow(10, Math.floor(Math.log10(span)) - 2) : 0.1;
        SpinnerNumberModel m = new SpinnerNumberModel(p.get(), p.min(), p.max(), step);
        JSpinner spinner = new JSpinner(m);
        JSpinner.NumberEditor ed = new JSpinner.NumberEditor(spinner, "0.######");
        ed.getFormat().setDecimalFormatSymbols(java.text.DecimalFormatSymbols.getInstance(Locale.ROOT));
        spinner.setEditor(ed);
        ed.getTextField().setColumns(7);
        if (!Double.isFinite(span) || span <= 0 || span > 1e7) {
            spinner.addChangeListener(e -> apply(p, Double.toString(m.getNumber().doubleValue())));
            return spinner;
        }
        final int steps = 1000;
        JSlider slider = new JSlider(0, steps, (int) Math.round((p.get() - p.min()) / span * steps));
        boolean[] syncing = {false};
        slider.addChangeListener(e -> {
            if (syncing[0]) return;
            syncing[0] = true;
            m.setValue(Math.min(p.max(), p.min() + span * slider.getValue() / steps));
            syncing[0] = false;
        });
        spinner.addChangeListener(e -> {
            apply(p, Double.toString(m.getNumber().doubleValue()));
            if (syncing[0]) return;
            syncing[0] = true;
            slider.setValue((int) Math.round((m.getNumber().doubleValue() - p.min()) / span * steps));
            syncing[0] = false;
        });
        return pair(slider, spinner);
    }

    private static JComponent pair(JSlider slider, JSpinner spinner) {
        JPanel p = new JPanel(new BorderLayout(4, 0));
        slider.setPreferredSize(new java.awt.Dimension(90, slider.getPreferredSize().height));
        slider.setMinimumSize(new java.awt.Dimension(40, slider.getPreferredSize().height));
        p.add(slider, BorderLayout.CENTER);
        p.add(spinner, BorderLayout.EAST);
        return p;
    }
}
