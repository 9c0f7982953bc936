package ua.lab4.gles.app.workbench

import android.content.Context
import android.graphics.drawable.GradientDrawable
import android.util.TypedValue
import android.view.Gravity
import android.widget.Button
import android.widget.LinearLayout
import android.widget.TextView
import org.joml.Vector3fc
import ua.lab4.gles.R
import ua.lab4.gles.app.gl.LightsState
import ua.lab4.gles.engine.lighting.LightingControls

/**
 * The workbench's point lights: a [line] saying how many there are and which one is selected, with a dot of its
 * colour ("Light 2 of 3 (touched last)"; in Nine Cubes that its one light is the camera's), and the buttons
 * «Додати світло» ([add]), «Прибрати світло N» ([remove], the light added last) and «Наступне світло» ([next]:
 * selects the next light without moving it, so one pointer or TalkBack can reach each light's colour and height
 * without pressing on its point). A button that cannot act is disabled and TalkBack hears why (the most lights,
 * light 1 stays, only one light, the camera's light). 48 dp targets; platform widgets only. [onAdd], [onRemove] and
 * [onNext] are called on a tap. It also names the light colour swatches and the
 * intensity slider after the selected light ([show]). UI thread only.
 */
class LightsRow(context: Context, onAdd: () -> Unit, onRemove: () -> Unit, onNext: () -> Unit) {
    private val res = context.resources
    private val light = res.getString(R.string.label_light_color)
    private val spokenIntensity = res.getString(R.string.spoken_intensity)
    private val dotSize = PanelStyle.px(context, DOT_DP)
    private val dot = GradientDrawable().apply {
        shape = GradientDrawable.OVAL
        setStroke(PanelStyle.px(context, 1f), EDGE)
        setBounds(0, 0, dotSize, dotSize)
    }

    /** How many lights and which one is selected, with its colour's dot. */
    val line: TextView = TextView(context).apply {
        setTextColor(PanelStyle.TEXT)
        setTextSize(TypedValue.COMPLEX_UNIT_SP, PanelStyle.TEXT_SP)
        gravity = Gravity.CENTER_VERTICAL
        minHeight = PanelStyle.px(context, PanelStyle.ROW_DP)
        compoundDrawablePadding = PanelStyle.px(context, PanelStyle.PADDING_DP)
        setCompoundDrawablesRelative(dot, null, null, null)
    }

    val add: Button = PanelStyle.button(context, R.string.light_add, onAdd)
    val remove: Button = PanelStyle.button(context, R.string.light_remove_none, onRemove)
    val next: Button = PanelStyle.button(context, R.string.light_next, onNext)

    /**
     * The buttons, one a line (as the model's radio pairs): side by side, at font scale 2.0 on a 360 dp phone the
     * second was cut off at the panel's edge, and halves of a landscape panel broke «Прибрати» inside the word.
     */
    val buttons: LinearLayout = LinearLayout(context).apply {
        orientation = LinearLayout.VERTICAL
        addView(add)
        addView(remove)
        addView(next)
    }

    /**
     * Shows [lights] (light 1's colour and intensity are [c]'s), and names and shows the selected light's colour in
     * the light [swatches] ("Light 2") and its intensity on the [intensity] slider ("intensity of light 2").
     */
    fun show(lights: LightsState, c: LightingControls, swatches: SwatchRow, intensity: SliderRow) {
        val j = lights.selected
        val hue = if (j == 0) c.lightColor else lights.hue(j)
        val several = lights.count > 1
        swatches.relabel(if (several) res.getString(R.string.label_light_n, j + 1) else light)
        swatches.show(hue)
        intensity.show(if (j == 0) c.intensity else lights.intensity(j))
        intensity.spokenName = if (several) res.getString(R.string.spoken_intensity_n, j + 1) else spokenIntensity
        showLine(lights, hue)
    }

    private fun showLine(lights: LightsState, selectedHue: Vector3fc) {
        val camera = lights.max == 1
        line.text = when {
            camera -> res.getString(R.string.lights_camera)
            lights.count == 1 -> res.getString(R.string.lights_one)
            else -> res.getString(R.string.lights_selected, lights.selected + 1, lights.count)
        }
        dot.setColor(PanelStyle.argb(selectedHue))
        val why = if (camera) res.getString(R.string.lights_why_camera) else null
        add.isEnabled = lights.canAdd
        add.contentDescription = disabled(add, why ?: res.getString(R.string.lights_why_full, lights.max))
        remove.isEnabled = lights.canRemove
        if (lights.canRemove) {
            remove.text = res.getString(R.string.light_remove, lights.count)
        } else {
            remove.setText(R.string.light_remove_none)
        }
        remove.contentDescription = disabled(remove, why ?: res.getString(R.string.lights_why_first))
        next.isEnabled = lights.count > 1
        next.contentDescription = disabled(next, why ?: res.getString(R.string.lights_why_one))
    }

    /** What TalkBack says for [button]: its text, and [why] it does nothing when it is disabled. */
    private fun disabled(button: Button, why: String): String? =
        if (button.isEnabled) null else res.getString(R.string.lights_disabled, button.text, why)

    private companion object {
        const val DOT_DP = 16f
        const val EDGE = 0xFF666666.toInt()
    }
}
