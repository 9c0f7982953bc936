package ua.lab4.gles.app.workbench

import android.annotation.SuppressLint
import android.content.Context
import android.graphics.drawable.GradientDrawable
import android.util.TypedValue
import android.view.Gravity
import android.view.View
import android.widget.Button
import android.widget.LinearLayout
import android.widget.TextView
import org.joml.Vector3fc
import ua.lab4.gles.R
import ua.lab4.gles.engine.lighting.ColorSwatch

/**
 * A label and one round button per [ColorSwatch] (plus, with [ownLabel], a first "own colours" choice = null, named
 * in its circle); the chosen one is ringed and selected. Each is a 48 dp Button that TalkBack names with the row
 * ("Light: white", "Surface: white"; [relabel] renames it: "Light 2: white"). [onPick] gets the swatch's colour (or
 * null) when the user taps one. UI thread only.
 */
@SuppressLint("ViewConstructor")
class SwatchRow(
    context: Context,
    label: String,
    ownLabel: String?,
    swatchNames: Map<ColorSwatch, String>,
    private val onPick: (Vector3fc?) -> Unit
) : LinearLayout(context) {
    /** The buttons with the colour each stands for (null = the objects' own colours). */
    val buttons: List<Pair<View, Vector3fc?>>

    /** The row's label ("Light", "Light 2", "Surface"). */
    private val title = TextView(context).apply {
        setTextColor(PanelStyle.TEXT)
        setTextSize(TypedValue.COMPLEX_UNIT_SP, PanelStyle.TEXT_SP)
        minWidth = PanelStyle.px(context, PanelStyle.LABEL_DP)
    }

    /** Each button's colour name, for its spoken description. */
    private val names: List<String>

    init {
        orientation = HORIZONTAL
        gravity = Gravity.CENTER_VERTICAL
        addView(title)
        val choices = ArrayList<Pair<String, Vector3fc?>>().apply {
            if (ownLabel != null) add(ownLabel to null)
            ColorSwatch.entries.forEach { add(swatchNames.getValue(it) to it.rgb) }
        }
        names = choices.map { it.first }
        buttons = choices.map { (name, rgb) ->
            val size = PanelStyle.px(context, PanelStyle.SWATCH_DP)
            val button = Button(context).apply {
                minWidth = 0
                minHeight = 0
                minimumWidth = 0
                minimumHeight = 0
                setPadding(0, 0, 0, 0)
                stateListAnimator = null
                isAllCaps = false
                if (rgb == null) {
                    text = name
                    gravity = Gravity.CENTER
                    setTextColor(PanelStyle.TEXT)
                    // dp, not sp: the word must fit its circle at any font scale (TalkBack reads the description).
                    setTextSize(TypedValue.COMPLEX_UNIT_DIP, OWN_TEXT_DP)
                }
                setOnClickListener { onPick(rgb) }
            }
            addView(
                button,
                LayoutParams(size, size).apply {
                    val m = PanelStyle.px(context, MARGIN_DP)
                    setMargins(m, m, m, m)
                }
            )
            button to rgb
        }
        relabel(label)
        show(null)
    }

    /** Names the row [label] ("Light 2"): its title and each button's description ("Light 2: white"). */
    fun relabel(label: String) {
        title.text = label
        for ((k, pair) in buttons.withIndex()) {
            pair.first.contentDescription = context.getString(R.string.swatch_description, label, names[k])
        }
    }

    /** Rings the button of [rgb] (none when it is no swatch). */
    fun show(rgb: Vector3fc?) {
        val ring = PanelStyle.px(context, RING_DP)
        for ((button, color) in buttons) {
            button.background = GradientDrawable().apply {
                shape = GradientDrawable.OVAL
                setColor(color?.let(PanelStyle::argb) ?: OWN_FILL)
                if (color == rgb) setStroke(ring, RING) else setStroke(ring / 2, EDGE)
            }
            button.isSelected = color == rgb
        }
    }

    private companion object {
        const val MARGIN_DP = 4f
        const val RING_DP = 3f
        const val RING = 0xFFFFFFFF.toInt()
        const val EDGE = 0xFF666666.toInt()

        /** "Own colours" is a dark grey circle with its name in it. */
        const val OWN_FILL = 0xFF444450.toInt()
        const val OWN_TEXT_DP = 10f
    }
}
