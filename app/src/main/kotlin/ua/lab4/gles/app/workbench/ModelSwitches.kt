package ua.lab4.gles.app.workbench

import android.content.Context
import android.view.View
import android.widget.CheckBox
import android.widget.CompoundButton
import android.widget.RadioButton
import android.widget.RadioGroup
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.ModelOption
import ua.lab4.gles.engine.lighting.ShaderOption

/**
 * The workbench's switches of the lighting model past its terms: one per engine [ModelOption], in
 * [ModelOption.SHOWN]'s order, as the option declares it — a check box (on: its first value; several lights may
 * force it: checked, disabled, with the forced label; a two-valued option) or a radio group with a button per value. Each reports an edit
 * of the controls to [edit] (the panel's, which ignores what [show] sets); platform widgets that TalkBack reads with
 * their state, at least 48 dp tall. UI thread only.
 */
class ModelSwitches(context: Context, private val edit: ((LightingControls) -> LightingControls) -> Unit) {
    /** The options' strings, resolved once. */
    private val strings = OptionStrings(context)

    /** One option's widget: a [CheckBox] or a [RadioGroup], and its buttons (one, or one per value). */
    class Switch(val option: ModelOption<*>, val view: View, val buttons: List<CompoundButton>)

    /** Every option's switch, in [ModelOption.SHOWN]'s order. */
    val switches: List<Switch> = ModelOption.SHOWN.map {
        if (it.switch.checkBox) checkBox(context, it) else group(context, it)
    }

    /** [option]'s check box. */
    fun checkBox(option: ModelOption<*>): CheckBox = switches.first { it.option === option }.view as CheckBox

    /** The radio button of [value]. */
    fun radio(value: ShaderOption): RadioButton = switches.first { it.option === ModelOption.of(value) }
        .let { it.buttons[it.option.values.indexOf(value)] as RadioButton }

    /**
     * Shows [c]'s options. An option [lights] force ([ModelOption.forcedBy]: several lights put the ambient term
     * outside F(D)) is shown checked and disabled with its forced label; the controls keep the user's choice for
     * when one light is left.
     */
    fun show(c: LightingControls, lights: Int) {
        for (s in switches) {
            val at = s.option.values.indexOf(c.options[s.option])
            if (s.view is CheckBox) {
                val forced = s.option.forcedBy(lights)
                s.view.isEnabled = !forced
                val label = s.option.forced?.takeIf { forced }?.label ?: s.option.switch.labels[0]
                s.view.setText(strings.id(label))
                s.view.isChecked = forced || at == 0
            } else {
                (s.view as RadioGroup).check(s.buttons[at].id)
            }
        }
    }

    private fun checkBox(context: Context, option: ModelOption<*>): Switch {
        val box = CheckBox(context).apply {
            setText(strings.id(option.switch.labels[0]))
            style(this)
            setOnCheckedChangeListener { _, on -> edit { it.with(option.values[if (on) 0 else 1]) } }
        }
        return Switch(option, box, listOf(box))
    }

    private fun group(context: Context, option: ModelOption<*>): Switch {
        val buttons = option.switch.labels.map { radio(context, strings.id(it)) }
        val group = RadioGroup(context).apply {
            // One button a line: at font scale 2.0 on a 360 dp phone a pair side by side cuts the second one off.
            orientation = RadioGroup.VERTICAL
            buttons.forEach { addView(it) }
            setOnCheckedChangeListener { _, id ->
                val at = buttons.indexOfFirst { it.id == id }
                if (at != -1) edit { it.with(option.values[at]) }
            }
        }
        return Switch(option, group, buttons)
    }

    private fun radio(context: Context, text: Int) = RadioButton(context).apply {
        id = View.generateViewId() // a RadioGroup tells its buttons apart by id
        setText(text)
        style(this)
    }

    private fun style(button: CompoundButton) {
        button.setTextColor(PanelStyle.TEXT)
        button.minHeight = PanelStyle.px(button.context, PanelStyle.ROW_DP)
        button.minWidth = PanelStyle.px(button.context, PanelStyle.ROW_DP)
    }
}
