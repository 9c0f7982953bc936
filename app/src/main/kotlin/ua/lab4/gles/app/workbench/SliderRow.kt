package ua.lab4.gles.app.workbench

import android.annotation.SuppressLint
import android.content.Context
import android.os.Build
import android.util.TypedValue
import android.view.Gravity
import android.widget.LinearLayout
import android.widget.SeekBar
import android.widget.TextView
import java.util.Locale
import ua.lab4.gles.R

/**
 * One workbench slider: "Ka 0.30" and a SeekBar on [scale]. [onValue] gets the value when the user moves the bar
 * (touch, stylus, mouse or keys), never when [show] sets it. TalkBack hears the coefficient's spoken name
 * ("intensity") and its value ("1.25") as the bar's state, not the SeekBar's percentage. UI thread only.
 */
@SuppressLint("ViewConstructor")
class SliderRow(context: Context, val scale: SliderScale, private val onValue: (Float) -> Unit) :
    LinearLayout(context) {
    private val label = TextView(context).apply {
        setTextColor(PanelStyle.TEXT)
        setTextSize(TypedValue.COMPLEX_UNIT_SP, PanelStyle.TEXT_SP)
        minWidth = PanelStyle.px(context, PanelStyle.LABEL_DP)
        importantForAccessibility = IMPORTANT_FOR_ACCESSIBILITY_NO // TalkBack hears it through the bar
    }

    /** The value shown. */
    private var shown = 0f

    /** What TalkBack calls the bar: the scale's name ("intensity") unless renamed ("intensity of light 2"). */
    var spokenName: String = context.getString(scale.spokenName)
        set(value) {
            field = value
            bar.contentDescription = value
            showLabel(shown)
        }

    /** The bar (public for tests and accessibility). */
    val bar = SeekBar(context).apply {
        max = SliderScale.STEPS
        contentDescription = spokenName
        minimumHeight = PanelStyle.px(context, PanelStyle.ROW_DP)
        setOnSeekBarChangeListener(object : SeekBar.OnSeekBarChangeListener {
            override fun onProgressChanged(seekBar: SeekBar, progress: Int, fromUser: Boolean) {
                if (!fromUser) return
                val v = scale.toValue(progress)
                showLabel(v)
                onValue(v)
            }

            override fun onStartTrackingTouch(seekBar: SeekBar) = Unit

            override fun onStopTrackingTouch(seekBar: SeekBar) = Unit
        })
    }

    init {
        orientation = HORIZONTAL
        gravity = Gravity.CENTER_VERTICAL
        addView(label, LayoutParams(LayoutParams.WRAP_CONTENT, LayoutParams.WRAP_CONTENT))
        addView(bar, LayoutParams(0, PanelStyle.px(context, PanelStyle.ROW_DP), 1f))
    }

    /** Shows [value] without calling [onValue]. */
    fun show(value: Float) {
        showLabel(value)
        bar.progress = scale.toProgress(value)
    }

    private fun showLabel(value: Float) {
        shown = value
        val digits = when {
            scale.logarithmic && value >= 10f -> "%.0f"
            scale == SliderScale.INTENSITY -> "%.2f"
            scale.logarithmic -> "%.1f"
            else -> "%.2f"
        }
        val number = digits.format(Locale.ROOT, value)
        label.text = context.getString(R.string.slider_value, scale.symbol, number)
        if (Build.VERSION.SDK_INT >= Build.VERSION_CODES.R) {
            bar.stateDescription = number
        } else {
            bar.contentDescription = "$spokenName $number"
        }
    }
}
