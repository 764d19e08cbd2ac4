name: bounce
seed: 1
time:
  duration_s: 0.57113724917082576
  time_step_s: 2.5000000000000002e-06
  rayleigh_fraction: 0.10000000000000001
  force_time_step: false
gravity_m_s2: [0, 0, -9.8100000000000005]
materials:
  - name: steel
    density_kg_m3: 7850
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 79000000000
  - name: glume
    density_kg_m3: 1097.5625983049611
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 10000000
interactions:
  - materials: [glume, steel]
    restitution: 0.40000000000000002
    static_friction: 0.625
    rolling_friction: 0.048000000000000001
  - materials: [glume, glume]
    restitution: 0.23200000000000001
    static_friction: 0.96599999999999997
    rolling_friction: 0.058999999999999997
  - materials: [steel, steel]
    restitution: 0.5
    static_friction: 0.29999999999999999
    rolling_friction: 0
contact:
  rolling_model: standard
  rolling_damping_ratio: 0.29999999999999999
  member_damping: shared
neighbour:
  skin_m: 0
  prune_fraction: 0.25
walls:
  - name: plate
    type: plane
    material: steel
    point_m: [0, 0, 0]
    normal: [0, 0, 1]
particles:
  - name: specimens
    material: glume
    fill: list
    velocity_m_s: [0, 0, 0]
    angular_velocity_rad_s: [0, 0, 0]
    spheres:
      - position_m: [-0.0017798611782476584, -0.0017998367585524966, 0.10005506683058824]
        radius_m: 0.00088234675035599164
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012741838790819753, -0.0012884827263364188, 0.10003949595171766]
        radius_m: 0.001113814216932513
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00076850657991629941, -0.00077712869412036815, 0.10002392507284709]
        radius_m: 0.0012446500464335711
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00026282928075062128, -0.00026577466190431747, 0.10000835419397652]
        radius_m: 0.001305343961602092
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00024284801841505872, 0.00024557937031176075, 0.099992783315105957]
        radius_m: 0.001305343961602091
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00074852531758073709, 0.00075693340252781121, 0.099977212436235391]
        radius_m: 0.0012446500464335713
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012542026167464133, 0.0012682874347438619, 0.099961641557364825]
        radius_m: 0.0011138142169325126
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017598799159120923, 0.0017796414669599403, 0.099946070678494259]
        radius_m: 0.00088234675035599088
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012611673260529183, 0.0014252151466162656, 0.10003373435212787]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0035899830853966435, -0.0033116822946704246, 0.10008498789194323]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0032449141971336282, 0.0036087721897516056, 0.099871527949425568]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016920971631861925, -0.001425719596579593, 0.098352674379280844]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001363486690671993, 0.0016638897770646938, 0.098266281869195365]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017255524494392978, -0.0013936595364285437, 0.10172272231371139]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001411823121938133, 0.0017811217889907062, 0.101623671348018]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0031882154084764106, -0.0010938556605793843, 0.1001452910139652]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011752540648634986, 0.0032521188356611939, 0.09984712959551352]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00042788778805347947, 0.00044204546334323776, 0.10179807715056512]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00049094168588493636, 0.00037334802269750188, 0.098202720941213767]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [9.82169023053813e-05, 0.0022314612096698272, 0.098998618660744123]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.002196261336832807, 0.0001679642978824953, 0.10072606282756902]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00016967760538059721, 0.0021225306995906979, 0.1008183338848402]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0021925589045941247, 3.8974868100957963e-05, 0.099159081838133642]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.002869715014555815, -0.0024303533857187808, 0.098883468278073691]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0028817132535449027, -0.0024600055490070147, 0.10124479918408626]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0024949057353808777, 0.0028645998072166228, 0.10110305985784999]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0024494037677870797, 0.002774344023907937, 0.098708631192173046]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011538804241901482, 0.0027759646990079181, 0.10102217396523985]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0026468364498589197, -0.00094821018320328078, 0.1011320820082256]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0027330683506353315, -0.0010490163483031557, 0.099001679765722966]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010932493662680462, 0.0026904118484568102, 0.098821644985184837]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0036215002929504648, -0.0021517788426737728, 0.10007344155277448]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020934802701553169, 0.0035850740822064102, 0.10023464317919921]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010067890586181614, 0.001166601909007615, 0.10111517991983474]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013504060003139088, -0.00039492299757211511, 0.10173258620282072]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00019300374073311463, 0.0013562849576968436, 0.098319416784084651]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001012556461616276, 0.0012028083463875652, 0.098922846951426377]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00036834294889400056, 0.0014148844022486204, 0.10165862636486528]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014480656530113979, -0.00020037530996210867, 0.098401941227558187]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-2.8526391510993754e-05, 0.0024891233422333452, 0.10005335213056898]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.002719439726265354, -0.00032480738509771547, 0.10018264631855488]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00064272696642791202, 0.0019948834731025318, 0.099899834705473395]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019976604578912207, 0.00062216938466056468, 0.099866224863713618]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020035949593772999, 0.0033129332545672849, 0.099128651560406178]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016100092682624848, 0.00043973895394623603, 0.098832600012405819]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001577156132631592, 0.0005263942713945632, 0.10115737114707081]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0033127687809645242, -0.0016734011309245105, 0.099454666220688673]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0035449712689397555, -0.0027452704925400081, 0.09952597544713436]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00065740907391600187, 0.0021594441335636549, 0.10134101697890019]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.003304534534628346, -0.0030061471083978244, 0.10084407545609578]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029643127943997901, 0.0033043214482571318, 0.09915211293705764]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022507915392163944, -0.00197906837219863, 0.098560161734286056]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029875281168405092, 0.0033536770308258785, 0.1006321666332628]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0031980016692989372, -0.0015291224793878269, 0.10077835726934323]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001760934596395247, 0.0023771923436175478, 0.098486150649103182]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.002265103849033008, -0.0019372589491869414, 0.10154990245421792]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00029037521722623168, 0.00057651182005126185, 0.098114855909719967]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0019554385538117164, 0.0023262774027348978, 0.10141347913121636]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0020006434993513809, -0.00062424029690809021, 0.10149589512865199]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0020723710287725928, -0.00063458591430214963, 0.098615655638020855]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00060192112701909072, -0.00032492432888378412, 0.098138852126487333]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018340441479133896, 0.0032054111721065101, 0.10081625456610174]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00065221309431559755, 0.0020500452828883355, 0.098517881738236959]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00047849703741041768, 0.0026331453279494522, 0.10072326713393263]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00061381303443418537, -0.00025812447002702889, 0.10188033256870402]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015471033861150165, 0.00097870144574692267, 0.09938226336218306]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015951874481638455, 0.00098615738933646897, 0.1005029550008705]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00056518131232692018, 0.0028053387069516648, 0.099434717397887215]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0027216645397295908, -0.00047984886693377553, 0.10059125649993328]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0028494131015673052, -0.0006484087869681668, 0.099554058929555253]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00036188306118265629, 0.001523696500118464, 0.10130351497799668]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00077856780815542645, 0.0017088930306372802, 0.10066591535557055]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011538046473036799, -0.00088373240352326724, 0.098219564198564688]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00028210117041107641, 0.00064174602035226686, 0.10185407982768471]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00077537725871023482, 0.0010848682078984449, 0.09815944443602044]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0005856848163393189, 0.0018080265968468054, 0.099182275028607464]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012129945689930619, -0.00079941197966977248, 0.1018217891948095]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00084876083317496538, 0.0012143548578674431, 0.10176832572373069]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00038966358786604767, 0.00097854241211770324, 0.098364360564839604]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00037340013666642641, 0.0015839778041956229, 0.09872255166828213]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00031859296364377602, 0.0010874418141477475, 0.10159671623661708]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017179099817351592, 0.0030277619572766641, 0.098902328981174806]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0033634581326700153, -0.0022791613448042455, 0.10085813262523591]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0029210560684331788, -0.0015999304571718961, 0.10114789154153883]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00089775466173801373, 0.0004895811863916481, 0.10162868964176965]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0028601335238373029, -0.0015862488072651314, 0.0989185086699369]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0026955518606639885, 0.0036928630253710865, 0.099685382765926284]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0036729132370827652, -0.002867343161337031, 0.10033583769428824]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022032122797873499, -0.0013741203929075992, 0.098529767794734144]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022498524053465104, -0.0013358823129352325, 0.10153729450979646]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011815561360422071, 0.00013602161370349604, 0.098383648385294092]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012170515066734315, 0.0031680506180741083, 0.099406646381839908]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001041748437505948, 0.0030607169979689091, 0.10052379587642285]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018944639878925565, 7.0554850668490268e-05, 0.09883300706138673]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015419849619671775, 0.003424656317325094, 0.10004332172962015]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019671837569886315, -7.4996728533214982e-05, 0.10124924823809577]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.003108504676354791, -0.0011242667899992393, 0.10057174141860384]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013119369898346145, 0.002174683239680592, 0.10148068771940752]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011269153272845164, 0.0015060009378637057, 0.099625403517367941]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0024530795722880632, -0.00030535489756163605, 0.099192334370116833]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00034252264233199846, 0.0025347662427362577, 0.099184413167058033]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0002255781221501135, 0.0023195111901438401, 0.099727028023725989]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019408613301626172, 0.00052091361152935506, 0.10066363295439287]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0033791295406505584, -0.0014922570836358785, 0.099937103532223043]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00098790982649981187, 0.0008786766527214227, 0.098635162966191237]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0001315844079334557, 0.0023346942417785265, 0.10044355071380651]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00093198108660181472, 0.00086528112216704956, 0.10141349214071875]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013009298667995414, 0.0023656166248610458, 0.098524180454761009]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0021552235111424361, 0.00031763112316983281, 0.099492395860016097]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0023317551103511822, 0.00018311811853768132, 0.10031332053981465]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0035940682206871666, -0.0023395381195684233, 0.099680635575864832]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0030348567285775241, -0.0027708410438531468, 0.099050899119349722]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0029713292751883591, -0.00076493346904492625, 0.10036196320813669]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018737532767265756, 0.00064968439843712106, 0.0994659351246516]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017970293654245911, 0.002683190436869523, 0.10125095877121922]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0029669718215635968, -0.0010109577605654147, 0.099357616140973409]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017080023239088148, -0.00066560415758134379, 0.098406490006796563]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00021668787167664617, 0.0020542519261236725, 0.10121453784023836]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00059304460714867989, 0.00286165243543082, 0.10036234968107435]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023411046261442342, 0.0032077567563885156, 0.10088974318494566]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0022788148011283851, 0.0035574458935658309, 0.099426073494463571]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0034863158116471989, -0.0032125619366383312, 0.099630667350942281]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00047440522563299011, 0.0018271271858381426, 0.10089624867710029]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00074286248000595453, 0.0015990093301690876, 0.10165338241041458]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00084005416501148756, 0.0017163727077729256, 0.09831218052396784]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015103216159468975, 0.0033794749724434781, 0.099631273407784618]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00030608414448558271, -2.8341348952871934e-05, 0.098116523375644721]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016322443777280241, -0.00072494675290240022, 0.10169778842384357]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0024188012843119593, 0.0033075370288059643, 0.099056489270102605]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00096015051754477331, 0.0017132787264026378, 0.099958251844886492]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00021763067872342012, 0.0026335374880314118, 0.099640047918303304]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013128797182679875, 0.00089027926488043888, 0.098925391448682856]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0033979047327010931, -0.0020940710437028372, 0.099383142426397675]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0025530369935084325, -0.00056928378205732663, 0.10098388908213705]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015499623685962768, 0.0011270259435842377, 0.10010234896854371]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00023970426537374894, 0.0020032687450551563, 0.09867133792117215]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0031780617086511632, -0.0019117161521701198, 0.10098547689161499]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00017824780562404971, 0.00064307840957203671, 0.098189172516041756]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0036974988196741528, -0.0025511974440615703, 0.10005282062320854]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0027141600512829906, 0.0030461434107064036, 0.098900150638711062]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001323117731002245, 0.0012895947688356083, 0.10044392235309957]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012801342170864879, 0.0008264574643268277, 0.10117782454675102]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00042948198566502817, 0.0023594245155453605, 0.10105024448626909]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00077464257249449384, 0.0025687807121819372, 0.10104227243205001]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025093013647914373, 0.0036589170534988063, 0.10023983519239604]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00020814899768651767, 0.0025939181308314964, 0.10040729216952463]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019440917214265808, -0.0010323919808424521, 0.10162801004220974]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019198812438622876, 0.00037426358129356174, 0.099133150888370075]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0034160364699870544, -0.001901526767535897, 0.10062985636538004]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014314240442103495, 0.0031726536639748583, 0.10066409121790899]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00090130142456277119, -0.00055312734551295878, 0.10186136721020989]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0026855571601231763, -0.00031194610176017847, 0.099734982348975237]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0021734566699317861, 0.0024911481280380549, 0.098555228986728499]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0035061931923324771, -0.0032172345098097398, 0.10051094341335788]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0030720886165205119, 0.0035567880556006265, 0.099486905688906307]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003169922169959585, 0.003535334516940053, 0.10030382015775662]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0027559961907954928, 0.0031245067484195043, 0.10089013159601806]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013351680869799984, 3.5392442518484146e-05, 0.10161090608120911]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010447677936452689, -0.00023619191439355549, 0.098239309763129043]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001903196648638037, 0.00028503210268790994, 0.10102487585885774]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00045391941428722736, 0.0020529915849598632, 0.10051754064452767]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-9.0907097302989039e-06, 0.00034624287076100667, 0.1018771842699543]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015529395394986271, 0.0020311947919774307, 0.098363802826731989]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002151293544736802, 0.0030429976144345254, 0.098841968815020984]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0021590629551139595, -0.00027454466715919117, 0.0988592392127884]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00056857066274491235, 0.00092964273980282572, 0.10181799862199381]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00030309437676598908, 5.1736237858377418e-05, 0.10188610513764582]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0033241287272660993, -0.0014370679119152961, 0.10037217794557929]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018783872241043135, 0.0034772018547969594, 0.099484560640656972]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014939346332562826, 0.0027050720123444885, 0.098695667049553362]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0025582494210073773, -0.0022401883970945653, 0.10141747857431416]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0025219472229048019, -0.0022584001853237922, 0.098696617572126027]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0031946571523760107, -0.0026416577537923705, 0.10102357472125686]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0029379200369713675, -0.0012209930201152724, 0.10095652408791086]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019739590238537735, -0.0017072148454221607, 0.098447366864163638]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0025152729917199399, -0.00012624657677917636, 0.10049228585927514]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016900753163161756, 0.0020612440666655167, 0.10152591137281523]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0036804006531845775, -0.0029381656297935155, 0.099896135367619876]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018218107926250178, -0.000280384071020217, 0.09858483798074498]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0023194187566584301, -0.00098336640550601533, 0.098669584812479852]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0032123387628785311, -0.0012880116857456572, 0.099603019709463947]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0023098673986723102, -0.00092057370801777066, 0.10140205777478781]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0003943171539007843, 0.00098913430306739737, 0.098168398729696765]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022309409607540222, -0.00040590299892007039, 0.10122077570520473]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0021324582455891829, 0.0034276959099576476, 0.10060850689072021]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0008836629621215065, -0.00060966512143487812, 0.098173467384520888]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014086419433505285, 0.0025470062500500892, 0.10128861390052431]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0006690028674025591, 0.0011824715812438437, 0.098622404490128796]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0022180670706664234, 0.0025935407304824051, 0.10127663374166378]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00065311996765904541, 0.0012011845340617994, 0.10136128579358833]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00087807326389580966, 0.0023747170319717956, 0.098650959078675604]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010118457189349963, -0.00014866593185655652, 0.10178625134180858]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-1.116121750904658e-05, 0.00027240494437830908, 0.098108606548134247]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014260301184806363, 0.0012236890645775855, 0.099695252956601657]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00097111415698579928, 0.0019367578266183373, 0.10154773062969603]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0025458232974692151, -0.0017356424754321324, 0.098677474364718534]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019963527427526604, -0.0016682181065783772, 0.10164556521610386]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0026801593105995176, -0.00067414633236068892, 0.099189306301817673]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00070670879468720006, 0.001491711762361316, 0.098915973208431554]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0004122684827474196, 0.0017192291577361723, 0.098416245867667215]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028779921405744199, 0.0037014776454949686, 0.10005780067175309]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00059652242341896649, 0.0029197079000109552, 0.09985682808875343]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-4.5587195998516763e-05, 0.0013627752862571873, 0.10156216755746719]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00020924280869739366, 0.0013205663831187672, 0.098451934165782282]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016306333570513555, 0.00076337063748384683, 0.10083655613431421]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019406220681072648, -0.0010365330560809193, 0.098447798739241352]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00092588285529944482, 0.0029115433615878308, 0.099204828850828514]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00048526028543642824, 0.0020578102653984773, 0.09952722890248536]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0030672577387556967, -0.0014045316607767407, 0.09922048419020045]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00072061025384740198, 0.0014963163344940812, 0.10104533875391281]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017221768871259942, 0.00092217359757156914, 0.099769681130736879]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00075828003627549136, 6.0568798722199789e-05, 0.098209661038202292]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00058483296220441594, 0.00078531984940940634, 0.10163163068545189]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00090849232394308514, 0.00042742162643953093, 0.098363386057209179]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015468351718048411, 0.00013740321062266945, 0.098591616681889746]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0030774257673145695, -0.00093784680309333315, 0.099769887262446261]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00013828264977893193, 0.00074715482200898614, 0.1017789605467756]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010737366931569128, 0.0013695038989559889, 0.098203714986225307]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00072204226330013733, 0.00014706601510088371, 0.10179883218267424]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017194313233170485, -0.00029093337401267202, 0.10153599898831379]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016406086914904352, 0.00070086836357696205, 0.099120704026356393]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012656070518307482, 0.0032606691579053931, 0.10026992446774406]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0028531466429900171, -0.00083654897126384322, 0.10077527422415802]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0033245920772435062, -0.0024975208251906563, 0.099231434143633182]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013138052486673572, 0.0029866159581718181, 0.099027082007371425]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0019029195025332432, 0.0027491684411009853, 0.098663315613110841]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.003581421272613571, -0.0022843454378769575, 0.10047945578571062]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0026206489667008554, -0.0013198294249390798, 0.10131010442647577]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00083015902569667267, 0.0028332630853694011, 0.10073880494734318]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0034971412119921019, -0.0017903946717748925, 0.10022284103846055]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020648739689785663, 0.0029571921893065548, 0.10108440638393625]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0029120368730999745, -0.00061365305202361082, 0.099968964358546741]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012809493696646582, 0.0004424358950936622, 0.10144934371945936]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010515310112547101, 0.0014038999064615674, 0.10076325895922209]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0035136461310274619, -0.0026595781712584307, 0.10069087556926949]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011325741118315847, 0.0015043535027316637, 0.10170256049191349]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0023728332128490921, -0.00019233778939867514, 0.10088162017564993]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00031189284461119687, 0.0027331410687586057, 0.10004479744779869]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015956989566552958, 0.003252379653816227, 0.099234733313115484]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00016222986171007152, 0.0010456487831387261, 0.10174880597551669]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014516855175270211, -0.0011143158462256356, 0.10178370107043856]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018251047480716781, 0.00081553312406535457, 0.10020638791286715]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.5143394069498916e-06, 0.00099938042016791415, 0.098243751623333375]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0031375592539300075, -0.0018701297035585468, 0.099113567492929058]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00015589106495531865, 0.0018672726107040432, 0.10114189589993475]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023004494756634045, 0.0036729501544810351, 0.099852085689906445]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00093038193418067811, 0.0015339058713208498, 0.099249503980002138]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0025943573907409858, -0.0017282675344012289, 0.10140756163625408]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012541422107028369, 0.00053263519892316857, 0.098605497357909938]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.002402167269518815, -0.00062502122800195663, 0.098888152392200931]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00080725826793130013, 0.0017874140945964379, 0.099562198017228848]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00046024086062865401, 0.0018234943119902604, 0.10148616208320456]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017297877063101193, 0.0034043310214410681, 0.10043395887321249]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0035032407572419518, -0.0018852721207752025, 0.099767042929676725]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00087973288984081251, 0.0030524997110818893, 0.099609682404223007]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00074227796471693032, 0.0018788252078851503, 0.10028282601793942]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011137099104723822, 0.0020141762634521107, 0.098386818460986125]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0032819936160771749, -0.0030152675428869171, 0.099305790531447419]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015276202735441656, -0.0010448430153975734, 0.098302047062689205]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013315018568304303, 0.0010827530333824573, 0.10083356580064136]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00058954854652198767, 0.001396386690573843, 0.098245083189714658]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013252521470424421, -0.00055170973787560431, 0.098279447239892917]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00025727077256015797, 0.0020944048318183566, 0.099197697518824221]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012424784407128865, 0.0012491775647251195, 0.099288629056591485]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00047453993847367524, 0.0023250363840970805, 0.098812711430526168]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001042331889707729, 0.0015866886858402767, 0.10036325526808385]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001014393567636402, 0.0023817060715445892, 0.1013051603342383]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.2300995877897507e-05, 0.0016645577860763471, 0.098549256033125074]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022593986148805784, 0.00030608868144918439, 0.09990589323043822]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0028795640027099909, -0.0020201213804802122, 0.10125990504903827]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0028396326878754288, -0.0020086482395211191, 0.098841535653172899]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00013928365369752295, 0.0023809026068724068, 0.10076690327616937]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0024267840585236815, -2.3216584577676463e-05, 0.099532481842250609]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025697142370237837, 0.0034606942813154369, 0.10061826347335526]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00088649165039425255, 0.0030871237405471763, 0.10012279188601708]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00036979981142832755, 0.0022184376810894233, 0.10011956819613793]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0020870582712277947, 0.00049975376639747719, 0.10026583472747526]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00070698618827224149, 0.0026278785969352479, 0.098982516728408881]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [8.2658331207064562e-05, 0.0016992646409767147, 0.10141699053605818]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00014797558007354899, 0.0019103629611147551, 0.0988501277035745]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018891983794446156, 0.0035621011331717048, 0.09988274469950173]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0026732556993098546, 0.0035226015564830192, 0.099312983097757157]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016383161885994936, 0.00017080354857316083, 0.10136243320250293]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00067614637280949722, 0.00073335731901612083, 0.098381550466164258]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-6.1312180539042424e-06, 0.0023843849466785149, 0.099379969758585263]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015512729856955291, 0.0029397408073690034, 0.10101201749174987]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0025089591656656473, -1.7229335308832817e-05, 0.099974484051641221]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0025636379420269258, -0.0013247082405481029, 0.098748943993207827]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014387696155108054, -0.0012431493228955658, 0.10008626122793556]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0032709612473313713, -0.0036269735611393124, 0.10009119441484754]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003572821402297009, 0.0032846994597239914, 0.09987790733583897]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001373353865541115, -0.0017407355798190478, 0.098358875483222266]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016818021526307039, 0.0013492966264946802, 0.09827247464965648]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014072373926976409, -0.0017082522865199963, 0.10172891508628908]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017323712945416026, 0.0014643220366058539, 0.1016299075655361]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010595471692912445, -0.0031976317189677185, 0.10018670394125034]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0032406839339415216, 0.0012108416517117614, 0.099887312229615971]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00041149426434788141, -0.00038752103893088981, 0.10181440720485008]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00041430046931225718, -0.00052130842873555992, 0.098220332294104984]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002249450576667989, 0.00010538359136741855, 0.099040470595249355]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00017903903780717173, -0.0021795598337131664, 0.10077227394674887]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0021078357392369375, -0.00012834990212316731, 0.10086264257174375]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [8.0878444516663164e-05, -0.0022078774019061182, 0.099203311227144542]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0023745486004832957, -0.0029197294320502084, 0.098893101667778358]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0024505250281005296, -0.0028861515536545129, 0.10125318788754781]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028132829502939011, 0.0025499456258178269, 0.10110925383970576]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0027706992291841813, 0.0024568057213611751, 0.098714881948084643]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0027417763683736888, 0.001206637262683714, 0.10105306624711936]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0009396225322971729, -0.0026354603146228248, 0.10116529560371536]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00099747872080555738, -0.0027643103726179255, 0.099035445406518416]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0027002534453182863, 0.0011021997236155855, 0.098852909013015744]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0021107682274275983, -0.0036448447378567548, 0.10010283262275201]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035553037132281724, 0.0021403448827400388, 0.1002630827391256]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011559982492273658, -0.00097089423711486076, 0.10115725662857886]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00041329511075476733, -0.0013210755173580042, 0.10175081755724835]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013867724916228736, 0.00017647587747334528, 0.098342641379428261]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012354068989229785, -0.0010188678222985499, 0.098966580747739008]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001377612897733858, 0.00041741663543828255, 0.10167826156317049]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00015212153809242285, -0.0014811649378561437, 0.098427153629570302]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0024877547223504555, 2.2670693447383176e-06, 0.10010230600928012]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00029685746936372506, -0.0027190604949655925, 0.10022977729979494]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020037702173045023, -0.0006206661514174571, 0.09995132191865802]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00064774979133030443, -0.0019923060157229682, 0.099917690930747316]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0033060394614553958, 0.0020257192536198058, 0.099153990426493713]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00048122402329722947, -0.0016270399129062287, 0.098873284648294771]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00052172539868297954, -0.0015479433983699364, 0.10119820457833849]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016239092825730351, -0.0033425114757369978, 0.099487522733654965]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0026942164508648538, -0.0035860767698533561, 0.099542526756901589]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0021248850735128338, 0.00070912847733295978, 0.10136956650848178]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0029837466628834992, -0.0033231837569346724, 0.10085031633692539]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0032858541535056669, 0.0029865401234756075, 0.099158368476872955]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019241785383499353, -0.0023018620320712463, 0.098566515942145355]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0033058009767788403, 0.0030391259840975332, 0.10063835858490788]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015070460368222685, -0.0032003044465519605, 0.10081125456228962]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023859939737636083, 0.0017594422738922166, 0.098498311087290458]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019410522842487662, -0.0022575211258506586, 0.10155620682971525]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00061010186390317062, 0.00026052398684845628, 0.098121076144572078]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0022752326122455245, 0.0020102229460735592, 0.10141970067755428]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00063037234215470087, -0.0019784878029045746, 0.10152255355233179]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00058320261636547906, -0.0021063403170123963, 0.098644627190300871]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00028124911943609178, -0.00064184646814897483, 0.098145090753196718]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003167294956578165, 0.001887751106783461, 0.10084219276434969]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020711339045752764, 0.00064771702223089716, 0.09854548663375659]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002612689824148526, 0.00052390932485890554, 0.1007647875404773]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00028796111653059669, -0.00058016594687447596, 0.10188667196980629]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010085010098479378, -0.0015470182713832796, 0.099431982269559682]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00099445615228570239, -0.0015732034852683123, 0.10055333613596035]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028091940760973082, 0.00058756693761994987, 0.099478374335921174]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00045987422386561158, -0.0027151903015533211, 0.10063525929762662]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00060650040250130469, -0.0028650933555115707, 0.099597694465992301]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015018327934617837, -0.00031822546896233066, 0.10133977329563762]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017043493705675772, -0.00074498945767288293, 0.10071422014383426]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0008351155328482153, -0.0011986948371794412, 0.098225764248380143]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.000601827171383779, 0.00032575882530299602, 0.10186030004997473]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011118375488043508, 0.00075234241084451111, 0.09816599022144229]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018304236594875426, -0.00057982843492619673, 0.099229280063389561]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00082102383006732753, -0.0011867990985081857, 0.10182941492784306]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011694190407341967, 0.00089744635725153693, 0.10177456408196264]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010149844602036886, -0.00040967998890904518, 0.098391687785871568]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016130247631523887, -0.00037921827732479633, 0.09876119727233601]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001059420818792519, -0.00027445777652232737, 0.1016235252919313]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0030287014243848909, 0.0017322986230548718, 0.098927830235762626]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022565453389221451, -0.0033731301424511201, 0.10087966745071723]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015883118001578486, -0.0029170899054780522, 0.10117381988511805]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00046778676870435937, -0.00085999190124071471, 0.10165525604931158]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0015314644291887917, -0.0028993807361335127, 0.098944357731613031]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0036669089229081349, 0.0027328648001530955, 0.099704280374602966]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.002830715236555354, -0.0036996926826557059, 0.10035222253242952]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013193404760848682, -0.0022476563930621469, 0.098546963390582443]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013397606781055177, -0.0022353316265773331, 0.10155500021039801]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00018146461747704134, -0.0012110602732503207, 0.098410165753437501]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031648227646951122, 0.0012430561711181665, 0.099444539984981858]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0030375596947568606, 0.0010882443210272145, 0.10056262409067904]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00011541882169377765, -0.0019158248289534237, 0.098872109035622477]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0034050728955099612, 0.0015833549265739041, 0.10007956783114848]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-7.6804993427956629e-05, -0.0019432698163052552, 0.1012860252787053]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010992650121646639, -0.0031100108450265781, 0.10061083088054057]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0021297996185223947, 0.0013663845176860052, 0.10149659911647146]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015260171813008627, -0.0011159087582279571, 0.099677015928850393]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00026100217297244082, -0.0024717986232310231, 0.099234980913279439]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025461939070942018, 0.00035686422774696579, 0.099227285267166454]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023268883872323226, -0.00020310733416522165, 0.099776685883981045]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00053017040282617547, -0.0019212224168494044, 0.10071170651305918]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014515390746954607, -0.0033973067282936412, 0.099974604521025648]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00091673614624373026, -0.0010036968066098547, 0.098672217573255505]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023268790134366268, -9.502044606859689e-05, 0.10049137975782013]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00084801981351857606, -0.00089390483675738143, 0.10144812179624102]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023789943955758825, 0.0013001587468849545, 0.098545154041493346]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00035247057739254607, -0.0021607385391882905, 0.099541182679413392]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00020387909736506828, -0.0023228649373592215, 0.10036265093011824]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022910655330415403, -0.0036273037787834914, 0.099705985301370426]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0027163321173042936, -0.0030856408979913256, 0.099057095968779971]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00073748382378656678, -0.0029726568203350518, 0.10040542234260499]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00068170188746270223, -0.0018758878320031369, 0.099515651128746038]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002637083573168191, 0.0018529596392907347, 0.10126730190218743]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00096372894541001564, -0.0029907751526838081, 0.099396588936281519]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00061431159997584817, -0.0017465055014057749, 0.098427767598855728]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020273078442989349, 0.00026480494743403546, 0.10124976318530948]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028469150688611253, 0.00063413824192063339, 0.10040619839917087]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031623277698227055, 0.0023961368165304861, 0.10090571996033414]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035414512720356281, 0.0023095744173796404, 0.099450637901163833]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0031641250009412469, -0.0035309851184749711, 0.09963693552574289]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018145010805159271, -0.00043501315060688432, 0.10094077901239355]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015574604285840965, 0.00079393711182898171, 0.1016692302936075]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017394234341165625, 0.00082752046618656796, 0.098329677620724545]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0033683786971984105, 0.001543145604297271, 0.09966742163482209]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.227362050231551e-05, -0.00034297630786967099, 0.09812271697910506]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0007392876085401029, -0.0016074614809430802, 0.1017151607663582]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0032972614910482642, 0.0024393493435863134, 0.099073579584128435]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017247613142604603, -0.00094023633369785613, 0.1000104864093953]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0026374173673206522, 0.00024204725570368135, 0.099687124512173472]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00092638346466517518, -0.0013227984641735397, 0.098968955984320692]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0020420770952796663, -0.0034340439292851739, 0.099409519853526113]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00055896356986577034, -0.0025400389472369322, 0.10102268348709617]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011426487047081829, -0.0015340983247694019, 0.10015473332066269]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020261216446920073, 0.00023774133983714822, 0.098706092408352805]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018938467777550008, -0.0031809137545538105, 0.10101046110407831]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00068060980947878889, -0.00020573591243311921, 0.09820588146453256]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0025087977368306834, -0.003725998116440483, 0.1000759466278162]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0030355958759766526, 0.0027284663862408047, 0.098906404125369926]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012958287858509795, -0.0012987263602776728, 0.1004948735721151]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00081787178772381875, -0.0012470149171488456, 0.10121864094477943]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023331724849764224, 0.00047799535654889039, 0.10108728050473836]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025386380359306445, 0.00082541302586593265, 0.10107659070415735]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0036242148521865481, 0.0025570411205662366, 0.1002615256701947]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025828187212548338, 0.00024701727561181439, 0.1004534910194807]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0010416718899599559, -0.001924259112181348, 0.1016455664872082]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00041343563978334878, -0.0019317680050686048, 0.099178545224911985]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018739084645049619, -0.00342562146542327, 0.10065985823874846]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031421982422804181, 0.0014818848851885454, 0.10069737407813201]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00057918807958768595, -0.00087147396748602391, 0.10186763387792609]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00027558151772467948, -0.0026937400161175479, 0.099781868070385638]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0024937883596567846, 0.0021745623270282479, 0.098561460992604058]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0031858901642856851, -0.0035337919843047259, 0.1005171748616247]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003530419474913477, 0.0031038168180174664, 0.099495822448296883]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0034917629354878688, 0.0032172572869293586, 0.1003100815224798]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0030742921553764064, 0.0028099328672292118, 0.10089632399716057]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.912656521970543e-05, -0.0013030653842359804, 0.10163725368433568]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0001893937713353497, -0.0010815633799779677, 0.098255950938834796]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00028680541197522455, -0.0018793605528359624, 0.10106748202661135]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002047522572555503, -0.00041919908641574856, 0.10056620583020676]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00030931497815006245, 3.1560549351559749e-05, 0.10188337880574745]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020449005662087549, 0.0015449866499096601, 0.098373373856097318]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0030401074127686424, 0.00216457734136997, 0.098859260558003398]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00022704600721362874, -0.0021839690314505067, 0.098896826318145725]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00088704492907137639, 0.00061489264188863059, 0.10182419449197054]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.8110701514756131e-05, -0.00026571273849243206, 0.10189235413516717]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0014055627877113388, -0.0033331985610105578, 0.10040950336354905]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003464709453901997, 0.0019094297301867971, 0.099515422306154719]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002712753711566923, 0.0015005055377498393, 0.098719378995329912]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022379054550640117, -0.0025567863307672865, 0.10142371081902174]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022029861432106687, -0.0025736314039166049, 0.098702822912985169]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0026241559362511053, -0.0032054876534785993, 0.10103467373844731]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012055119279894646, -0.0029331427275910808, 0.10099022783268648]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016533785890692884, -0.0020240464827211394, 0.098453603709337714]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00010680398078438009, -0.0025065514778923863, 0.10053914226939219]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020111255309341728, 0.001743948143035649, 0.10153215735748683]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0028927793262639948, -0.0037165766851892886, 0.099911458424609009]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00023138518515506738, -0.0018522115893016648, 0.098615779476851392]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00093009557531739814, -0.0023564431454436386, 0.098696613890485188]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012427016741682099, -0.0032346162691487611, 0.099641338709123617]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00092120457313861232, -0.0022929978142044276, 0.10142907400566811]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010203606517231606, 0.00037041162097740162, 0.098180578313802641]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00040401342797050956, -0.0022114668407292514, 0.10125631831145857]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0033901580319375449, 0.0021847033898209326, 0.10063297525494898]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0005633376146508064, -0.00092624465435533012, 0.098179699267008827]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025046868711388441, 0.0014637782319152838, 0.10130993729327298]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012170137290021539, -0.00068149034960083882, 0.098659096665418347]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025420811893054999, 0.0022733155620768266, 0.10128293738865186]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0011816371117965958, -0.00061211729741325962, 0.10139698072252028]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023904892391482095, 0.00087998691833135576, 0.098680382908869074]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00017207496639248384, -0.00097861658889737495, 0.10180258895819756]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00030968553767234109, -4.4689899025096202e-05, 0.098114848574532454]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012458645450546589, -0.0014169610471715278, 0.099747234274017701]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018945596056260032, 0.0010241109470742673, 0.10156569612498194]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016797117168414928, -0.0025916259366759314, 0.098694324438040937]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0016770732252727335, -0.0019837640392151921, 0.10165177675212325]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00062701094590992689, -0.0027032856291477557, 0.099229250001059907]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.001520832114711343, -0.00070978077086078755, 0.098959309688963118]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017451799650096762, 0.00040190445080693282, 0.098442177464369951]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0036660815916641221, 0.002922603940071703, 0.10007313283602903]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029148637935510302, 0.00062847670678285608, 0.099901931078884093]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013322041976951433, 1.0954837644263065e-06, 0.10158897228624117]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013531086683573684, -0.00022351529748810447, 0.098482329483813566]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00076557227077415576, -0.0016048142858390638, 0.10088317396211784]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00098326573474024964, -0.0019826942738829468, 0.098466423965798439]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029157224790257981, 0.00094497248719440329, 0.099243540887833409]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020721918143834987, -0.00046973554894396975, 0.099576983756668569]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.001353341381939334, -0.003098405854592208, 0.099253828180659406]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014836905713081492, -0.00068220787894699114, 0.10108822310202602]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00094638887493680144, -0.001715186540150723, 0.099821597684864746]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00010455886810053685, -0.00079218025623017311, 0.098226447442089929]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00075977046043233332, -0.00054356007490093756, 0.10165778974713373]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00047002852442798232, -0.00093497910064718954, 0.098390204977416545]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00018297877255560993, -0.0015721826678253739, 0.09862526995757448]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00089747271907513089, -0.0030923079571961113, 0.099812297928143195]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00071355003913453727, -9.4716721757099541e-05, 0.10179553282636135]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0013920762638012965, 0.0010548869216219854, 0.098209908235717361]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00011997974316135911, -0.00068510957018802217, 0.10181521359687687]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00030119471142437066, -0.0016925854371691747, 0.10156359057285491]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00073696950869445198, -0.0016489069571698814, 0.099166959460296952]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0032398662154961384, 0.0013094965490807985, 0.10030833338919168]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00081858178033873165, -0.0028473220774207276, 0.10081485638410331]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0024432842469904207, -0.0033685228344405224, 0.099248579857755398]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029897858891571134, 0.0013302338687137042, 0.099059687964052803]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0027527439964161547, 0.0019092816089719871, 0.098679848823557847]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0022517542544662678, -0.0035984636207449855, 0.10050532426184153]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0013149513458100767, -0.0026102585034394289, 0.101335506581511]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028083814599799872, 0.00087817355154662174, 0.10077729097363734]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017538570451625791, -0.0035132932548567392, 0.1002567563753408]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029111931080012809, 0.0021207697211846981, 0.1011008713982204]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00057919456790526058, -0.0029192156095514889, 0.10001434946223473]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00042861624947630451, -0.0012471384376212113, 0.10148260306695719]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014006777776320505, -0.0010196332892064472, 0.10081096632028133]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0026318339805383546, -0.0035310786033337831, 0.10070803109486766]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014573530835122668, 0.0011833724253086301, 0.10170887901900492]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00018218784581682594, -0.0023573662286569944, 0.10092423885883522]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0027279390866797744, 0.00034534754299595037, 0.10009180127183218]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0032481326904114545, 0.0016192691187146295, 0.099266881168192114]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010090831850785239, 0.00020869837730606592, 0.10176528138227865]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0011323347749734457, -0.0014299321710456558, 0.10178991399213128]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00083237255621866504, -0.0018108682218843824, 0.10025808874268111]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010336652846291566, -2.0700777657688578e-05, 0.098263831968055451]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018159006987387627, -0.0031763330726846807, 0.099139280165591898]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018461170079346473, -0.00011132441767002269, 0.10118084467232712]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0036482912688124512, 0.0023408697284548635, 0.099878307753609952]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015590389248052051, -0.00092640424463774108, 0.09929793529640811]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0017255051198155475, -0.0025869596369098627, 0.10142446502930284]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00057444858614480226, -0.0012745724571039698, 0.098641072322721332]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00057518790037183981, -0.0024306363000115377, 0.098923696006923592]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018049029405848016, -0.00079420107209127633, 0.099613017229069387]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0017884472894682628, 0.0005108196386180504, 0.10151200214378546]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003374892601419187, 0.0017784636231504237, 0.10046596414681194]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0018396691386303148, -0.0035293902967428788, 0.09979940747066389]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003049208495947516, 0.00090839347819521147, 0.099651889232825377]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0018813566119327651, -0.0007141291598787335, 0.10033386844246828]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0020325147382981349, 0.0011061157383176934, 0.098404693673677116]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0029628521669683478, -0.0033306770216939433, 0.099311999381366978]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00099348294345652033, -0.0015727342603761524, 0.098312438625829016]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0010814697942746244, -0.0013020018550109216, 0.10088050980896018]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0014237392393294274, 0.00057195084127002152, 0.098261312246862811]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.00050237450097139619, -0.0013649648327371067, 0.098295456203381912]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0021126245060672567, -0.00024777740977530312, 0.099243803482656698]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0012772253163124564, -0.0012410613276868788, 0.099337649522321617]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023423065253524449, 0.00047911105115869886, 0.098849048554566527]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0015911845417617351, -0.0010160319804944982, 0.10041448994264376]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023436649845641473, 0.0010679788638219732, 0.1013310211140057]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016925322205344592, 3.9748178529571849e-06, 0.098581944684295805]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00033399869603195788, -0.0022569820085494492, 0.099956347393412637]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0020110776382487915, -0.0028784518553547724, 0.10127680132343063]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0019524761256097566, -0.0028854305869906367, 0.098858795153515575]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023635782586683158, 0.00018261841650409701, 0.1008101766003261]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.4064343107570392e-05, -0.0024355222388739522, 0.09957996818864788]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0034178974158543853, 0.0026224295710594926, 0.10063476475225949]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0030736473627221818, 0.0009255441487343363, 0.10016534267848375]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0022197844834662135, -0.00034086458146651434, 0.10016994817744694]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00051853598120512072, -0.0020753712367551722, 0.10031652618015176]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0026390390184963058, 0.00071841876992023821, 0.099020104531851547]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0016699793318983931, 0.00013050542488127713, 0.10144787163249666]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0019342063636431221, -0.00014747040237660865, 0.098890636246823399]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035416253105907932, 0.0019289973211318904, 0.0999148924222346]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035042785501621012, 0.0027012965050834743, 0.099329150525006321]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00016289926600970644, -0.0016093488864800378, 0.10139747558406031]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00077283913134365589, -0.00069868406558027199, 0.098409740265878509]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023960366519201379, 1.0307502362651398e-05, 0.099426703580932335]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029011124547018456, 0.001605686065870123, 0.10103827841994316]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [1.2302105579080585e-05, -0.0025090075287096179, 0.10002353481858126]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [-0.0012700849988704595, -0.0026031346585192149, 0.098774109875325242]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
plants:
  []
factories:
  []
output:
  interval_s: 0.57113724917082576
  vtk: false
  probes: []
  progress_interval_s: 5
  checkpoint_every: 0
divergence:
  max_overlap_fraction: 1
