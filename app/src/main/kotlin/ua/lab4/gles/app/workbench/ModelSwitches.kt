package ua.lab4.gles.app.workbench

import android.content.Context
import android.widget.CheckBox
import android.widget.RadioButton
import android.widget.RadioGroup
import ua.lab4.gles.R
import ua.lab4.gles.engine.lighting.AmbientPlacement
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.ReflectionModel
import ua.lab4.gles.engine.lighting.ShadingRate

/**
 * The workbench's switches of the lighting model past its terms (the engine's [LightingControls] options): the
 * ambient term inside or outside F(D) ([ambientInside]; with several lights it stands outside, and the switch says
 * so, disabled), the highlight's model Phong | Blinn-Phong ([reflection]) and the shading rate per fragment | per
 * vertex ([shading]). Each reports an edit of the controls to [edit] (the panel's, which ignores what [show] sets);
 * platform widgets that TalkBack reads with their state, at least 48 dp tall. UI thread only.
 */
class ModelSwitches(context: Context, private val edit: ((LightingControls) -> LightingControls) -> Unit) {
    val ambientInside: CheckBox = CheckBox(context).apply {
        setText(R.string.model_ambient_inside)
        style(this)
        setOnCheckedChangeListener { _, inside ->
            edit { it.copy(ambientPlacement = if (inside) AmbientPlacement.INSIDE_F else AmbientPlacement.OUTSIDE_F) }
        }
    }

    val phong: RadioButton = radio(context, R.string.model_phong)
    val blinnPhong: RadioButton = radio(context, R.string.model_blinn)
    val perFragment: RadioButton = radio(context, R.string.model_per_fragment)
    val perVertex: RadioButton = radio(context, R.string.model_per_vertex)

    /** Phong | Blinn-Phong. */
    val reflection: RadioGroup = group(context, phong, blinnPhong) { id ->
        val model = if (id == blinnPhong.id) ReflectionModel.BLINN_PHONG else ReflectionModel.PHONG
        edit { it.copy(reflection = model) }
    }

    /** Per fragment | per vertex. */
    val shading: RadioGroup = group(context, perFragment, perVertex) { id ->
        val rate = if (id == perVertex.id) ShadingRate.PER_VERTEX else ShadingRate.PER_FRAGMENT
        edit { it.copy(shading = rate) }
    }

    /**
     * Shows [c]'s options. [lights] > 1 puts the ambient term outside F(D) whatever the controls say: the switch then
     * says so, checked and disabled ("Ambient outside F(D): several lights"); the controls keep the user's choice
     * for when one light is left.
     */
    fun show(c: LightingControls, lights: Int) {
        val forced = lights > 1
        ambientInside.isEnabled = !forced
        ambientInside.setText(if (forced) R.string.model_ambient_forced else R.string.model_ambient_inside)
        ambientInside.isChecked = forced || c.ambientPlacement == AmbientPlacement.INSIDE_F
        reflection.check(if (c.reflection == ReflectionModel.BLINN_PHONG) blinnPhong.id else phong.id)
        shading.check(if (c.shading == ShadingRate.PER_VERTEX) perVertex.id else perFragment.id)
    }

    private fun radio(context: Context, text: Int) = RadioButton(context).apply {
        id = android.view.View.generateViewId() // a RadioGroup tells its buttons apart by id
        setText(text)
        style(this)
    }

    private fun group(context: Context, a: RadioButton, b: RadioButton, onPick: (Int) -> Unit) =
        RadioGroup(context).apply {
            // One button a line: at font scale 2.0 on a 360 dp phone a pair side by side cuts the second one off.
            orientation = RadioGroup.VERTICAL
            addView(a)
            addView(b)
            setOnCheckedChangeListener { _, id -> if (id != -1) onPick(id) }
        }

    private fun style(button: android.widget.CompoundButton) {
        button.setTextColor(PanelStyle.TEXT)
        button.minHeight = PanelStyle.px(button.context, PanelStyle.ROW_DP)
        button.minWidth = PanelStyle.px(button.context, PanelStyle.ROW_DP)
    }
}
