#!/usr/bin/env bash
# Android packaging steps called by Maven (app/pom.xml passes the environment):
#   resources    merge the manifest, aapt2 compile + link -> resources.ap_, R.java, aapt-rules.pro
#   aar-classes  unzip classes.jar from the androidx.test .aar files Robolectric needs
#   apks         D8 -> debug APK, R8 -> release APK; zipalign; apksigner
# Release signing: set LAB4_KEYSTORE, LAB4_KEY_ALIAS, LAB4_STORE_PASSWORD, LAB4_KEY_PASSWORD;
# otherwise both APKs are signed with the Android Studio debug key (~/.android/debug.keystore).
set -euo pipefail

need() { command -v "$1" >/dev/null || { echo "error: '$1' not found (Debian package: $2); run ./lab4 setup" >&2; exit 1; }; }
FRAMEWORK_RES=/usr/share/android-framework-res/framework-res.apk

merged_manifest() {
  # What AGP's manifest merger adds: package (the namespace), version and <uses-sdk>.
  sed -e "0,/<manifest /s//<manifest package=\"$APP_ID\" android:versionCode=\"$VERSION_CODE\" android:versionName=\"$VERSION_NAME\" /" \
      -e "s|^\(\s*\)<application|\1<uses-sdk android:minSdkVersion=\"$MIN_SDK\" android:targetSdkVersion=\"$TARGET_SDK\" />\n\1<application|" \
      "$APP_DIR/src/main/AndroidManifest.xml" > "$OUT_DIR/AndroidManifest.xml"
}

resources() {
  need aapt2 aapt
  [ -f "$FRAMEWORK_RES" ] || { echo "error: $FRAMEWORK_RES missing (Debian package: android-framework-res)" >&2; exit 1; }
  mkdir -p "$OUT_DIR" "$GEN_DIR"
  merged_manifest
  aapt2 compile --dir "$APP_DIR/src/main/res" -o "$OUT_DIR/res.zip"
  # Debug: android:debuggable="true", as AGP's debug build type (so the checking GL runs); resources.ap_ is also
  # what Robolectric reads. Release: not debuggable.
  aapt2 link -I "$FRAMEWORK_RES" --manifest "$OUT_DIR/AndroidManifest.xml" --debug-mode \
    --java "$GEN_DIR" --proguard "$OUT_DIR/aapt-rules.pro" --output-text-symbols "$OUT_DIR/R.txt" \
    -o "$OUT_DIR/resources.ap_" "$OUT_DIR/res.zip"
  aapt2 link -I "$FRAMEWORK_RES" --manifest "$OUT_DIR/AndroidManifest.xml" \
    -o "$OUT_DIR/resources-linked.ap_" "$OUT_DIR/res.zip"
  # As AGP's shrinkResources does for a release: the resource table keeps ids and values but not the names (the
  # code reaches every resource through R, never by name), which saves ~2 KB of the uncompressed resources.arsc;
  # and as AGP's release resource optimisation does, the files get short paths (res/drawable/ic_workbench.xml ->
  # res/-B.xml): shorter zip entries and string pool, nothing reads a resource by its path.
  aapt2 optimize --enable-resource-obfuscation --enable-resource-path-shortening \
    -o "$OUT_DIR/resources-release.ap_" "$OUT_DIR/resources-linked.ap_"
}

aar_classes() {
  for aar in "$ROBOLECTRIC_DEPS"/*.aar; do
    name=$(basename "$aar" .aar); name=${name%-*}
    unzip -p "$aar" classes.jar > "$ROBOLECTRIC_DEPS/$name-classes.jar"
  done
}

debug_keystore() {
  local ks=$HOME/.android/debug.keystore
  if [ ! -f "$ks" ]; then
    mkdir -p "$HOME/.android"
    keytool -genkeypair -keystore "$ks" -storepass android -alias androiddebugkey -keypass android \
      -keyalg RSA -keysize 2048 -validity 10000 -dname "CN=Android Debug,O=Android,C=US" >/dev/null 2>&1
    echo "created the Android debug key $ks"
  fi
}

# package <dex dir> <name>: resources + dex + engine resources (shaders) -> aligned, signed APK
package_apk() {
  local dex=$1 name=$2 work="$OUT_DIR/$2"
  rm -f "$work"-*.apk
  local resources=$OUT_DIR/resources.ap_
  [ "$name" = release ] && resources=$OUT_DIR/resources-release.ap_
  cp "$resources" "$work-unaligned.apk"
  touch -t 198001010000 "$dex"/classes*.dex  # fixed timestamps: the same sources give the same APK bytes
  (cd "$dex" && zip -9 -X -q "$work-unaligned.apk" classes*.dex)
  (cd "$OUT_DIR/javares" && zip -9 -X -q -r "$work-unaligned.apk" .)
  zipalign -f -p 4 "$work-unaligned.apk" "$work-aligned.apk"
  local ks=$HOME/.android/debug.keystore alias=androiddebugkey sp=android kp=android
  if [ "$name" = release ] && [ -n "${LAB4_KEYSTORE:-}" ]; then
    ks=$LAB4_KEYSTORE alias=${LAB4_KEY_ALIAS:?set LAB4_KEY_ALIAS} sp=${LAB4_STORE_PASSWORD:?set LAB4_STORE_PASSWORD}
    kp=${LAB4_KEY_PASSWORD:-$sp}
  fi
  # The v1 (JAR) signature only below minSdk 24, as AGP signs (AGP change 84863c5, "Disable v1 signing for minSdk
  # 24+"): Android 7+ verifies v2/v3 and ignores META-INF's JAR signature, which cost the APK ~2.8 KB.
  local v1=true
  [ "$MIN_SDK" -ge 24 ] && v1=false
  apksigner sign --ks "$ks" --ks-key-alias "$alias" --ks-pass "pass:$sp" --key-pass "pass:$kp" \
    --v1-signing-enabled "$v1" --v2-signing-enabled true --v3-signing-enabled true --v4-signing-enabled false \
    --out "$OUT_DIR/Lab4_GLES-$name.apk" "$work-aligned.apk"
  rm -f "$work-unaligned.apk" "$work-aligned.apk"
}

apks() {
  need zipalign zipalign; need apksigner apksigner; need zip zip
  debug_keystore
  local cp; cp=$(tr ':' ' ' < "$OUT_DIR/runtime-classpath.txt")
  # android-all has no java.* classes: the JDK provides them as a library for D8/R8.
  local jdk=${JAVA_HOME:-$(dirname "$(dirname "$(readlink -f "$(command -v java)")")")}
  # Java resources of the libraries (the engine's shaders) go to the APK root, as AGP does.
  rm -rf "$OUT_DIR/javares" "$OUT_DIR/dex-debug" "$OUT_DIR/dex-release"
  mkdir -p "$OUT_DIR/javares" "$OUT_DIR/dex-debug" "$OUT_DIR/dex-release"
  for jar in $cp; do unzip -q -o "$jar" 'ua/lab4/gles/shaders/*' -d "$OUT_DIR/javares" 2>/dev/null || true; done
  find "$OUT_DIR/javares" -exec touch -t 198001010000 {} +  # same bytes on every build
  [ -n "$(ls -A "$OUT_DIR/javares")" ] || { echo "error: no shader resources found in the engine jar" >&2; exit 1; }
  # shellcheck disable=SC2086
  java -cp "$R8_JAR" com.android.tools.r8.D8 --debug --min-api "$MIN_SDK" \
    --lib "$ANDROID_JAR" --lib "$jdk" --output "$OUT_DIR/dex-debug" "$APP_JAR" $cp
  # shellcheck disable=SC2086
  java -cp "$R8_JAR" com.android.tools.r8.R8 --release --min-api "$MIN_SDK" \
    --lib "$ANDROID_JAR" --lib "$jdk" --pg-conf "$APP_DIR/proguard-rules.pro" --pg-conf "$OUT_DIR/aapt-rules.pro" \
    --pg-map-output "$OUT_DIR/release-mapping.txt" --output "$OUT_DIR/dex-release" "$APP_JAR" $cp
  package_apk "$OUT_DIR/dex-debug" debug
  package_apk "$OUT_DIR/dex-release" release
}

case "${1:-}" in
  resources) resources ;;
  aar-classes) aar_classes ;;
  apks) apks ;;
  *) echo "usage: $0 resources|aar-classes|apks" >&2; exit 2 ;;
esac
